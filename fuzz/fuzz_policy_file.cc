// ParsePolicy on arbitrary text; a parsed policy fills a learner and survives a round trip.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "ltt/core/error.h"
#include "ltt/domains/pacman/features/feature_set.h"
#include "ltt/learn/make_learner.h"
#include "ltt/learn/policy_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const ltt::Policy p = ltt::ParsePolicy(text, "fuzz.policy");
    const std::string algorithm = p.algorithm == "unknown" ? "q" : p.algorithm;
    auto learner = ltt::MakeLearner(algorithm, ltt::FeatureSetSize(p.features), p.params);
    p.ApplyTo(*learner);
    const ltt::Policy back =
        ltt::ParsePolicy(ltt::FormatPolicy(p), "round-trip.policy", p.features);
    if (back.weights != p.weights || back.bias != p.bias) std::abort();
  } catch (const ltt::Error&) {
    // bad input, reported as such
  }
  return 0;
}
