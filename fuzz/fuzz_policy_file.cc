// ParsePolicy on arbitrary text, with the registry's domains checking the files that name
// them (plain ones too); a parsed policy fills a learner and survives a round trip.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "ltt/core/error.h"
#include "ltt/learn/make_learner.h"
#include "ltt/learn/policy_file.h"
#include "ltt/registry/registry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const ltt::FileDomainLookup domains = ltt::FileDomains();
    const ltt::Policy p = ltt::ParsePolicy(text, "fuzz.policy", {}, domains);
    const std::string algorithm = p.algorithm == "unknown" ? "q" : p.algorithm;
    auto learner = ltt::MakeLearner(algorithm, static_cast<int>(p.weights.size()), p.params);
    p.ApplyTo(*learner);
    const ltt::Policy back =
        ltt::ParsePolicy(ltt::FormatPolicy(p), "round-trip.policy", p.features, domains);
    if (back.weights != p.weights || back.bias != p.bias) std::abort();
  } catch (const ltt::Error&) {
    // bad input, reported as such
  }
  return 0;
}
