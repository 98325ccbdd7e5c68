// One teacher advising one learner under one budget: the only place that asks a teacher,
// spends advice and tells the teacher where episodes and its session begin and end. The
// advised student (training runs, Python trials), `ltt watch` and the browser hint system
// (play) all drive a teacher through it, so the rules below hold for all of them:
//   - the teacher is asked only in training episodes, while budget is left and its session
//     is open; evaluation episodes (test games) never reach it;
//   - advice spends one piece of the budget, so the budget is never exceeded;
//   - after every decision it was asked about or shown, the teacher hears which action was
//     executed (Teacher::AfterDecision): a student may be overridden, a player may ignore a
//     hint;
//   - a teacher that observes the whole run (Zimmer's) keeps hearing of steps and episodes
//     after the budget ran out, and one that steps past its budget is shown those decisions
//     (Teacher::ObserveDecision), until the session is stopped.
// The caller computes what the teacher reads (the acting policy's view and values) only when
// NextDecision() says the teacher will see the decision.
#pragma once

#include <optional>
#include <span>

#include "ltt/core/rng.h"
#include "ltt/learn/observation.h"
#include "ltt/teach/acting_policy.h"
#include "ltt/teach/budget.h"
#include "ltt/teach/teacher.h"

namespace ltt {

class AdvisingSession {
 public:
  // What the teacher does at the coming decision.
  enum class Role {
    kNone,     // nothing: an evaluation episode, the budget spent, or the session over
    kAsk,      // it is asked whether to advise (budget is left)
    kObserve,  // it is shown the decision without a budget to spend (ObserveDecision)
  };

  // Throws ltt::Error when the teacher needs the learner's intended action and it is not
  // announced. `budget` is the trial's: the session is the only place that spends it.
  AdvisingSession(Teacher& teacher, Budget& budget, bool intention_known);

  bool intention_known() const { return intention_known_; }
  const Budget& budget() const { return budget_; }

  // An episode starts (`episode` counts training episodes from 0).
  void BeginEpisode(int episode, bool evaluation);
  Role NextDecision() const;
  // Shows the teacher the coming decision (NextDecision() is not kNone) and returns true when
  // it advises: one piece of the budget is then spent, and the caller executes values.best.
  // `intended` is the learner's intended action index, given only when it is announced.
  bool Decide(const Observation& acting, const ActingValues& values, std::optional<int> intended,
              std::span<const double> learner_q, Rng& rng);
  // The action index executed at the decision just decided (the advice, or the learner's own
  // move): the teacher's after-decision hook.
  void Executed(int action);
  // After the step that followed a decision, whether or not the teacher saw it.
  void AfterStep(double reward, bool episode_end);
  // After the episode, with its score.
  void EndEpisode(double score);
  // Stop consulting the teacher from now on; ends its session if it is still open.
  void Stop();

  // Whether the teacher was asked (kAsk) at the last decision.
  bool asked_this_step() const { return asked_step_; }
  int advice_this_episode() const { return advice_this_episode_; }
  // The 0-based training episode in which the last piece of advice was spent, if it was.
  std::optional<int> budget_finish_episode() const { return finish_episode_; }
  bool session_ended() const { return session_ended_; }

 private:
  // after the budget ran out, a teacher that observes the whole run still gets its rewards
  bool ObservingWholeRun() const {
    return !evaluation_ && teaching_ && !session_ended_ && teacher_.observes_whole_run();
  }
  void EndTeacherSession();

  Teacher& teacher_;
  Budget& budget_;
  bool intention_known_;
  int episode_ = 0, step_ = 0, advice_this_episode_ = 0;
  bool evaluation_ = false, teaching_ = true, session_ended_ = false;
  bool asked_step_ = false, shown_step_ = false, advised_step_ = false, asked_episode_ = false;
  std::optional<int> finish_episode_;
};

}  // namespace ltt
