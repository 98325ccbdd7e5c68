// Whether the student announces its intended action before it acts: a teacher reading the
// intention (Mistake Correcting, the known-intention learned teachers) needs it known.
// Experiment files, the CLI and Python spell it "known" or "unknown".
#pragma once

#include <string>

namespace ltt {

enum class Intention { kUnknown, kKnown };

// "known" or "unknown"; anything else throws ltt::Error "intention 'X': expected known or
// unknown".
Intention ParseIntention(const std::string& text);
std::string IntentionName(Intention intention);
inline bool IsKnown(Intention intention) { return intention == Intention::kKnown; }
inline Intention IntentionOf(bool known) { return known ? Intention::kKnown : Intention::kUnknown; }

}  // namespace ltt
