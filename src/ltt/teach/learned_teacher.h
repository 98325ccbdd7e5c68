// Learned teachers: Q-Teaching (the paper's Algorithm 1, off-student and on-student) and
// Zimmer et al.'s teacher adapted to Pac-Man. Both learn WHEN to advise over teaching
// actions {no-advise, advise}; the acting policy Q_Sigma says WHAT.
//
// Teaching state (the paper's S_T = <student state, b, Q_Sigma>, with its f1..f4):
//   x = [f1 advised last decision, f2 budget left / B, f3 student episode / H,
//        (f4, known-intention variants only: intended != greedy, or the announced action
//         one-hot over the action ids),
//        (gap / S, and with a known intention (Q(a*) - Q(intended)) / S), phi_Sigma(s, a*)]
// Two forms of Q_T:
//   - action values (value_form separate or shared): Q_T linear in x with one weight block
//     (x, 1) per teaching action, learned by Watkins Q(lambda). The paper's reading; its
//     value is linear in b, and fails to learn when to advise (docs/results/learned-teachers.md).
//   - afterstate (Q-Teaching only): Q_T(s, advise) = r_T + gamma_T W(b - 1, x),
//     Q_T(s, no-advise) = gamma_T W(b, x), with W tiled over b / B (afterstate_value.h);
//     x then holds everything but f2, which the tiles replace.
// Rewards: Q-Teaching r_T = Q_Sigma(s, a*) - Q_Sigma(s, a^) on advice, 0 otherwise, with
// a^ = argmin Q_Sigma (off-student) or the announced intention (on-student). Zimmer: the
// domain's measure of the student's progress (Domain::ZimmerStepReward and
// ZimmerEpisodeReward; on Pac-Man, our stand-in: the step reward / 100, plus at each episode
// end max(0, (G_e - mean of the previous 10 episodes' scores) / 100); on Mountain Car,
// Zimmer's own: -1 a step and a bonus at the goal).
// A session is one student's training; the teacher's episode ends when the budget runs
// out or at the horizon. Learner: alpha 0.002, lambda 0.9, gamma 0.999 (the paper gives
// alpha and lambda; gamma is our choice). docs/decisions.md explains each choice.
#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

#include "ltt/learn/domain.h"
#include "ltt/learn/q_lambda.h"
#include "ltt/teach/afterstate_value.h"
#include "ltt/teach/teacher.h"

namespace ltt {

enum class TeacherKind { kQTeachOff, kQTeachOn, kZimmer };
enum class TeachingValueForm { kSeparate, kShared, kAfterstate };
// separate | shared | afterstate
TeachingValueForm ParseTeachingValueForm(const std::string& name);
std::string TeachingValueFormName(TeachingValueForm form);
TeacherKind ParseTeacherKind(const std::string& name);  // qteach-off, qteach-on, zimmer
std::string TeacherKindName(TeacherKind kind);

// The most acting features a teaching state takes: any dense view (Pac-Man's 16 depth
// features, the gridworld's 20 coordinates); sparse views leave phi_Sigma out.
inline constexpr int kMaxActingFeatures = 4096;
// gap_scale's "measure it": training sets the scale to the mean gap over the first
// kGapScaleEpisodes episodes of a student learning without advice.
inline constexpr double kAutoGapScale = -1.0;
inline constexpr int kGapScaleEpisodes = 5;
// The most hat functions f2 may take.
inline constexpr int kMaxBudgetTiles = 1024;

struct LearnedTeacherConfig {
  TeacherKind kind = TeacherKind::kQTeachOff;
  bool intention_known = false;  // adds f4
  // f4 as the announced action, one-hot over the kMaxActions action ids, instead of the
  // indicator "the announced action is not the acting policy's"
  bool intention_one_hot = false;
  int budget = 1000;        // B, normaliser of f2
  int horizon = 500;        // H, normaliser of f3 (Zimmer: episodes per session)
  int acting_features = 7;  // size of phi_Sigma (a dense view's, up to kMaxActingFeatures)
  LearnerParams params = Defaults();
  // Beyond the paper's teaching state (each off by default, so the paper's state is kept):
  // gap_scale > 0 adds the acting policy's importance gap / gap_scale as a feature, so a
  // linear Q_T can learn a threshold on how important a state is, and, when the intention
  // is known, the size of the student's mistake (Q_Sigma(s, a*) - Q_Sigma(s, intended)) /
  // gap_scale; acting_state = false drops phi_Sigma(s, a*). (No reward scale: with linear
  // Q_T from zero weights, scaling the reward scales every weight and changes no choice.)
  double gap_scale = 0.0;
  bool acting_state = true;
  // budget_feature = false leaves f2 (budget left / B) out of the teaching state
  bool budget_feature = true;
  // budget_tiles = K > 0 gives f2 as K + 1 hat functions over b / B (knots at 0, 1/K, ..., 1;
  // at most two are non-zero, and they sum to 1) instead of one linear feature, so Q_T can
  // follow the concave value of the budget left and its slope, on which the decision turns
  // (docs/results/learned-teachers.md). 0 keeps the single linear f2.
  int budget_tiles = 0;
  // value_form shared: Q_T(no-advise) = V(x) and Q_T(advise) = V(x) + A(x), one value block
  // both actions share plus an advise-only block, instead of one independent block per
  // action (the same number of weights), so the small difference between the two is learned
  // directly rather than as the difference of two large, separately learned values.
  // afterstate: the afterstate value W of afterstate_value.h over budget_tiles tiles.
  TeachingValueForm value_form = TeachingValueForm::kSeparate;

  static LearnerParams Defaults() {
    LearnerParams p;
    p.alpha = 0.002;
    p.lambda = 0.9;
    p.gamma = 0.999;
    p.epsilon = 0.0;
    return p;
  }
  // |x|: the teaching features of one action block, without its bias
  int state_size() const {
    return 2 + budget_size() + intention_size() + (gap_scale > 0 ? (intention_known ? 2 : 1) : 0) +
           (acting_state ? acting_features : 0);
  }
  bool afterstate() const { return value_form == TeachingValueForm::kAfterstate; }
  int intention_size() const { return intention_known ? (intention_one_hot ? kMaxActions : 1) : 0; }
  int num_weights() const {
    return afterstate() ? budget_tiles * (state_size() + 1) : 2 * (state_size() + 1);
  }
  // the features f2 takes in x: none, one linear, or budget_tiles + 1 hats (afterstate:
  // none, the budget is W's tiling)
  int budget_size() const {
    if (!budget_feature || afterstate()) return 0;
    return budget_tiles > 0 ? budget_tiles + 1 : 1;
  }
  void Validate() const;  // throws ltt::Error naming the bad value
};

// The settings a teacher of this kind is trained with unless told otherwise (ltt
// train-teacher's and [[teacher]] blocks' defaults). Q-Teaching: the afterstate value over 16
// budget tiles, the gap feature at its measured scale, alpha 0.01, lambda 0.9, gamma_T
// 0.9999 (chosen on the teaching-only task and Pac-Man: docs/results/learned-teachers.md).
// Zimmer's teacher: action values linear in the teaching state, alpha 0.002, lambda 0.9,
// gamma 0.999.
LearnedTeacherConfig DefaultTeachingConfig(TeacherKind kind);

class LearnedTeacher final : public Teacher {
 public:
  explicit LearnedTeacher(const LearnedTeacherConfig& config);

  std::string name() const override { return TeacherKindName(config_.kind); }
  bool needs_intention() const override {
    return config_.kind != TeacherKind::kQTeachOff || config_.intention_known;
  }
  // Zimmer's reward is the student's progress, so it sees the episodes after the budget too
  bool observes_whole_run() const override { return config_.kind == TeacherKind::kZimmer; }
  const LearnedTeacherConfig& config() const { return config_; }
  // The domain whose measure of the student's progress is Zimmer's reward (not owned; the
  // Pac-Man measure when none is set).
  void set_domain(const Domain* domain) { domain_ = domain; }

  // Training: epsilon-greedy teaching actions and learning; otherwise greedy and frozen.
  void SetTraining(bool training, double epsilon);
  // Forget the session in progress (a new student begins).
  void BeginSession();

  bool ShouldAdvise(const AdviceContext& context, Rng& rng) override;
  void AfterStudentStep(double reward, bool episode_end) override;
  void EndStudentEpisode(double score) override;
  void EndSession() override;

  // The action-value forms' learner (separate or shared value forms).
  QLambda& q_learner() { return learner_; }
  const QLambda& q_learner() const { return learner_; }
  // The learned weights, whichever the form (the bias is the action values' own; 0 for
  // the afterstate form), and setting them (sizes as num_weights()).
  double bias() const;
  std::span<const double> weights() const;
  void SetWeights(double bias, std::span<const double> weights);
  bool AllFinite() const;
  // The reward of the last consulted decision (what the next transition will carry).
  double pending_reward() const { return pending_reward_; }

 private:
  void BuildTeachingState(const AdviceContext& c);
  void BuildTeachingObservation();
  // r_T of advising now: Q_Sigma(a*) - Q_Sigma(baseline) (Q-Teaching; 0 for Zimmer)
  double AdviceReward(const AdviceContext& c) const;
  bool ShouldAdviseAfterstate(const AdviceContext& c, Rng& rng);

  LearnedTeacherConfig config_;
  std::vector<double> state_;  // x, sized once to state_size()
  QLambda learner_;
  AfterstateValue afterstate_;
  bool training_ = false;
  double epsilon_ = 0.0;
  bool started_ = false, ended_ = false;
  bool advised_last_ = false;
  double pending_reward_ = 0.0;
  // Zimmer: the session's last kRecent episode scores, a ring (no allocation per episode)
  static constexpr int kRecent = 10;
  const Domain* domain_ = nullptr;
  std::array<double, kRecent> recent_scores_{};
  int recent_count_ = 0, recent_next_ = 0;  // scores held; slot the next one goes to
  Observation teaching_obs_;
};

}  // namespace ltt
