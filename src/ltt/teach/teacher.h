// A teacher decides WHEN to advise; the acting policy decides WHAT (its greedy action).
// Teachers see observations and numbers, never the game, so other domains plug in.
//
// Lifecycle within one student training run (an AdvisingSession drives it):
//   BeginStudentEpisode(e)      at each training episode that starts with budget left (or
//                               that it observes, below)
//   ShouldAdvise(context)       at each training decision while budget is left
//   AfterDecision(action, adv)  after each decision it was asked about or shown: the action
//                               executed there (advised, or the student's or player's own)
//   AfterStudentStep(r, end)    after the step that followed a consulted decision
//   EndStudentEpisode(score)    after a training episode in which it was consulted
//   EndSession()                once: the budget ran out, or the run stops consulting it
// A teacher that observes the whole run (Zimmer's: its reward is the student's later
// progress) keeps getting BeginStudentEpisode, AfterStudentStep and EndStudentEpisode after
// the budget ran out,
// until the run stops teaching; only then does its session end.
// Test (evaluation) episodes never reach a teacher.
#pragma once

#include <optional>
#include <span>
#include <string>

#include "ltt/core/rng.h"
#include "ltt/learn/observation.h"
#include "ltt/teach/acting_policy.h"

namespace ltt {

struct AdviceContext {
  const Observation& acting;    // the state under the acting policy's features
  const ActingValues& values;   // Q_Sigma of each action, greedy, worst, gap
  std::optional<int> intended;  // the student's intended action index, if it announces it
  int budget_left = 0;
  int budget_total = 0;
  int student_episode = 0;  // 0-based training episode of the student
  int episode_step = 0;     // decisions already taken in this episode
  // The student's own Q-values of the legal actions (its view, in the same action order),
  // for student-initiated advising: a student asks when they say it is unsure.
  std::span<const double> student_q = {};
};

class Teacher {
 public:
  virtual ~Teacher() = default;
  virtual std::string name() const = 0;
  // Teachers that compare with the student's intended action refuse to run without it.
  virtual bool needs_intention() const { return false; }
  virtual bool observes_whole_run() const { return false; }
  // A teacher that also takes a step at each training decision after the budget ran out
  // (Zimmer's, while it learns: "no advice" is then its one action) is shown those
  // decisions through ObserveDecision, until its session ends.
  virtual bool observes_decisions_after_budget() const { return false; }
  virtual void ObserveDecision(const AdviceContext& /*context*/) {}
  virtual void BeginStudentEpisode(int /*episode*/) {}
  virtual bool ShouldAdvise(const AdviceContext& context, Rng& rng) = 0;
  // The action index executed at the decision just shown (in the context's action order),
  // and whether it was this teacher's advice: a player may ignore a hint, and a teacher that
  // learns from what was done needs to know.
  virtual void AfterDecision(int /*executed*/, bool /*advised*/) {}
  virtual void AfterStudentStep(double /*reward*/, bool /*episode_end*/) {}
  virtual void EndStudentEpisode(double /*score*/) {}
  virtual void EndSession() {}
};

}  // namespace ltt
