// The defaults of a teaching run, each written here once: a trial's advice budget (the
// paper's B) and a learned teacher's training schedule. Every spec, option struct, file
// reader and binding that has such a default takes it from here.
#pragma once

namespace ltt {

inline constexpr int kDefaultBudget = 1000;  // pieces of advice, the paper's B
// learned teachers' training: sessions, Q-Teaching's session horizon H, Zimmer's session
// span (the student's whole run), and the exploration rate at the first session
inline constexpr int kDefaultTrainingSessions = 500;
inline constexpr int kDefaultTeachingHorizon = 500;
inline constexpr int kDefaultZimmerSpan = 1000;
inline constexpr double kDefaultTeachingEpsilonStart = 0.5;

}  // namespace ltt
