#include "ltt/run/intention.h"

#include "ltt/core/error.h"

namespace ltt {

Intention ParseIntention(const std::string& text) {
  if (text == "known") return Intention::kKnown;
  if (text == "unknown") return Intention::kUnknown;
  throw Error("intention '" + Shorten(text) + "': expected known or unknown");
}

std::string IntentionName(Intention intention) {
  return intention == Intention::kKnown ? "known" : "unknown";
}

}  // namespace ltt
