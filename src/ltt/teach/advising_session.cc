#include "ltt/teach/advising_session.h"

#include "ltt/core/check.h"
#include "ltt/core/error.h"

namespace ltt {

AdvisingSession::AdvisingSession(Teacher& teacher, Budget& budget, bool intention_known)
    : teacher_(teacher), budget_(budget), intention_known_(intention_known) {
  if (teacher.needs_intention() && !intention_known)
    throw Error(
        "teacher '" + teacher.name() +
        "' needs the student's intended action: use intention known (the student announces it)");
}

void AdvisingSession::EndTeacherSession() {
  teacher_.EndSession();
  session_ended_ = true;
}

void AdvisingSession::BeginEpisode(int episode, bool evaluation) {
  evaluation_ = evaluation;
  episode_ = episode;
  step_ = 0;
  advice_this_episode_ = 0;
  asked_step_ = shown_step_ = advised_step_ = asked_episode_ = false;
  // a teacher that observes the whole run hears of the episodes after its budget too
  if (!evaluation && teaching_ && (!budget_.exhausted() || ObservingWholeRun()))
    teacher_.BeginStudentEpisode(episode);
}

AdvisingSession::Role AdvisingSession::NextDecision() const {
  if (evaluation_ || !teaching_ || session_ended_) return Role::kNone;
  if (!budget_.exhausted()) return Role::kAsk;
  // a teacher that keeps stepping after the budget ran out sees those decisions too
  return teacher_.observes_decisions_after_budget() ? Role::kObserve : Role::kNone;
}

bool AdvisingSession::Decide(const Observation& acting, const ActingValues& values,
                             std::optional<int> intended, std::span<const double> learner_q,
                             Rng& rng) {
  const Role role = NextDecision();
  LTT_CHECK(role != Role::kNone);
  // the seen decisions of an episode are its first ones (the budget only runs out), so
  // counting them counts the episode's decisions for every context a teacher reads
  const int step = step_++;
  shown_step_ = true;
  advised_step_ = false;
  if (role == Role::kObserve) {
    teacher_.ObserveDecision(
        AdviceContext{acting, values, intended, 0, budget_.total(), episode_, step, learner_q});
    return false;
  }
  const AdviceContext context{acting,          values,   intended, budget_.remaining(),
                              budget_.total(), episode_, step,     learner_q};
  asked_step_ = asked_episode_ = true;
  if (!teacher_.ShouldAdvise(context, rng)) return false;
  budget_.Spend();
  advised_step_ = true;
  ++advice_this_episode_;
  if (budget_.exhausted()) finish_episode_ = episode_;
  return true;
}

void AdvisingSession::Executed(int action) {
  if (shown_step_) teacher_.AfterDecision(action, advised_step_);
}

void AdvisingSession::AfterStep(double reward, bool episode_end) {
  if (asked_step_) {
    teacher_.AfterStudentStep(reward, episode_end);
    // the session ends with the budget, unless the teacher's reward is what follows it
    if (budget_.exhausted() && !session_ended_ && !teacher_.observes_whole_run())
      EndTeacherSession();
  } else if (ObservingWholeRun()) {
    teacher_.AfterStudentStep(reward, episode_end);
  }
  asked_step_ = shown_step_ = advised_step_ = false;
}

void AdvisingSession::EndEpisode(double score) {
  if (!evaluation_ && (asked_episode_ || ObservingWholeRun())) teacher_.EndStudentEpisode(score);
}

void AdvisingSession::Stop() {
  if (teaching_ && !session_ended_) EndTeacherSession();
  teaching_ = false;
}

}  // namespace ltt
