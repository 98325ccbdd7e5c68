// The learners' hyperparameters, each named once: the key that student specs
// ("sarsa:custom:alpha=0.01"), experiment files' [[acting]] keys, `ltt train`'s flags,
// Python's Learner(**params) and LearnerParams::Validate use, with its member, its range
// and its meaning.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "ltt/learn/learner.h"

namespace ltt {

struct LearnerParamField {
  std::string_view key;           // "alpha"
  double LearnerParams::*member;  // &LearnerParams::alpha
  double lo = 0.0, hi = 1.0;      // the range, lo excluded when lo_open
  bool lo_open = false;
  std::string_view meaning;  // for help texts
};

inline constexpr std::size_t kLearnerParamCount = 5;
// alpha, epsilon, gamma, lambda, beta: the order of help texts and of error lists.
std::span<const LearnerParamField> LearnerParamFields();
// The field of `key`, or null.
const LearnerParamField* FindLearnerParamField(std::string_view key);
// The field of a member: its key wherever one member is named (a teacher's own alpha).
const LearnerParamField& LearnerParamFieldOf(double LearnerParams::*member);
// "alpha, epsilon, gamma, lambda or beta"
std::string LearnerParamKeyList();
// "a number in (0, 1]", what the field's range reads as in errors
std::string LearnerParamRange(const LearnerParamField& field);

}  // namespace ltt
