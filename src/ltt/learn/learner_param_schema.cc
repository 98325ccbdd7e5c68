#include "ltt/learn/learner_param_schema.h"

#include <array>

#include "ltt/core/error.h"

namespace ltt {
namespace {

constexpr std::array<LearnerParamField, kLearnerParamCount> kFields{{
    {"alpha", &LearnerParams::alpha, 0.0, 1.0, true, "step size of the values"},
    {"epsilon", &LearnerParams::epsilon, 0.0, 1.0, false, "exploration probability while training"},
    {"gamma", &LearnerParams::gamma, 0.0, 1.0, false, "discount (Sarsa, Q); unused by R-learning"},
    {"lambda", &LearnerParams::lambda, 0.0, 1.0, false, "trace decay"},
    {"beta", &LearnerParams::beta, 0.0, 1.0, false, "step size of the average reward (R-learning)"},
}};

}  // namespace

std::span<const LearnerParamField> LearnerParamFields() { return kFields; }

const LearnerParamField* FindLearnerParamField(std::string_view key) {
  for (const LearnerParamField& f : kFields)
    if (f.key == key) return &f;
  return nullptr;
}

const LearnerParamField& LearnerParamFieldOf(double LearnerParams::*member) {
  for (const LearnerParamField& f : kFields)
    if (f.member == member) return f;
  throw Error("learner parameter: a member with no field in the schema");
}

std::string LearnerParamKeyList() {
  std::string out;
  for (std::size_t i = 0; i < kFields.size(); ++i) {
    if (i > 0) out += i + 1 == kFields.size() ? " or " : ", ";
    out += kFields[i].key;
  }
  return out;
}

std::string LearnerParamRange(const LearnerParamField& f) {
  // the ranges are 0..1 today; a wider one would be written out the same way
  const auto number = [](double v) {
    std::string s = std::to_string(v);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  };
  return std::string("a number in ") + (f.lo_open ? "(" : "[") + number(f.lo) + ", " +
         number(f.hi) + "]";
}

}  // namespace ltt
