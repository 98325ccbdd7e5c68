// Learned teachers: what Q-Teaching (the paper's Algorithm 1, q_teaching.h) and Zimmer et
// al.'s teacher (zimmer_teacher.h) share. Both learn WHEN to advise over the teaching
// actions {no-advise, advise}; the acting policy Q_Sigma says WHAT. Their settings are in
// teaching_config.h; this is the interface training, teacher files and trials use, and the
// weights of whichever teaching value the config chose.
// docs/decisions.md explains each choice.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "ltt/learn/domain.h"
#include "ltt/learn/q_lambda.h"
#include "ltt/teach/linear_teaching_value.h"
#include "ltt/teach/teacher.h"
#include "ltt/teach/teaching_config.h"
#include "ltt/teach/teaching_weights.h"

namespace ltt {

class LearnedTeacher : public Teacher {
 public:
  explicit LearnedTeacher(const LearnedTeacherConfig& config);
  LearnedTeacher(const LearnedTeacher&) = delete;
  LearnedTeacher& operator=(const LearnedTeacher&) = delete;

  std::string name() const override { return TeacherKindName(config_.kind); }
  bool needs_intention() const override {
    return config_.kind != TeacherKind::kQTeachOff || config_.intention_known;
  }
  const LearnedTeacherConfig& config() const { return config_; }
  // The domain whose measure of the student's progress is Zimmer's reward (not owned; the
  // Pac-Man measure when none is set). Q-Teaching ignores it.
  void set_domain(const Domain* domain) { domain_ = domain; }

  // Training: exploring and learning; otherwise greedy and frozen. `epsilon` is the
  // session's exploration rate (Zimmer's tiled teacher explores at its own constant
  // params.epsilon instead).
  virtual void SetTraining(bool training, double epsilon) = 0;
  // Forget the session in progress (a new student begins).
  virtual void BeginSession() = 0;

  // The learned weights, whichever the form (the bias is the linear forms' own; 0 for the
  // others), and setting them (sizes as config().num_weights()).
  double bias() const;
  std::span<const double> weights() const;
  void SetWeights(double bias, std::span<const double> weights);
  bool AllFinite() const;

  // The linear forms' learner; fails for the others.
  QLambda& q_learner();
  const QLambda& q_learner() const { return const_cast<LearnedTeacher*>(this)->q_learner(); }
  // The reward of the last consulted decision (what the next transition will carry).
  double pending_reward() const { return pending_reward_; }
  // The teaching reward earned in the session so far, undiscounted (keep_best's measure).
  double session_return() const { return session_return_; }

 protected:
  // A teacher of another form than the linear ones points `other_` at that form's weights.
  void UseOtherForm(TeachingWeights* other) { other_ = other; }

  LearnedTeacherConfig config_;
  // the linear forms' value (held at its smallest when the teacher uses another form)
  LinearTeachingValue linear_;
  TeachingWeights* other_ = nullptr;
  const Domain* domain_ = nullptr;
  double pending_reward_ = 0.0;
  double session_return_ = 0.0;
};

// A learned teacher of config.kind in config.value_form, with zero weights.
std::unique_ptr<LearnedTeacher> MakeLearnedTeacher(const LearnedTeacherConfig& config);

}  // namespace ltt
