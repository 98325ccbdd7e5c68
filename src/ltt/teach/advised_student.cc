#include "ltt/teach/advised_student.h"

#include "ltt/core/error.h"

namespace ltt {

AdvisedStudent::AdvisedStudent(Learner& student, int student_view, ActingPolicy& acting,
                               Teacher& teacher, Budget& budget, bool intention_known)
    : student_(student),
      view_(student_view),
      acting_(acting),
      teacher_(teacher),
      budget_(budget),
      intention_known_(intention_known) {
  if (teacher.needs_intention() && !intention_known)
    throw Error(
        "teacher '" + teacher.name() +
        "' needs the student's intended action: use intention known (the student announces it)");
}

void AdvisedStudent::StopTeaching() {
  if (teaching_ && !session_ended_) {
    teacher_.EndSession();
    session_ended_ = true;
  }
  teaching_ = false;
}

void AdvisedStudent::StartEpisode(Environment& env, bool test, Rng& rng) {
  test_ = test;
  step_ = 0;
  advice_this_episode_ = 0;
  consulted_step_ = consulted_episode_ = false;
  acting_pending_ = false;
  env.Observe(view_, obs_);
  student_.StartEpisode(obs_, test, rng);
  // a teacher that observes the whole run hears of the episodes after its budget too
  if (!test && teaching_ && (!budget_.exhausted() || Observing()))
    teacher_.BeginStudentEpisode(episode_);
}

int AdvisedStudent::Act(Environment& env, Rng& rng) {
  consulted_step_ = false;
  const bool advising = !test_ && teaching_ && !budget_.exhausted();
  // a teacher that keeps stepping after the budget ran out sees those decisions too
  const bool observing = !advising && !test_ && teaching_ && !session_ended_ &&
                         teacher_.observes_decisions_after_budget();
  if (advising || observing || (!test_ && gaps_ != nullptr)) {
    // the acting policy's view is computed only while advice is possible (or its gaps are
    // recorded, or the teacher observes), and not at all when it is the student's own view (the
    // student has just extracted it)
    if (acting_.view() == view_)
      acting_obs_.CopyFrom(student_.current());
    else
      env.Observe(acting_.view(), acting_obs_);
    LTT_DCHECK(acting_obs_.num_actions() == student_.current().num_actions());
  }
  if (!advising && !test_ && gaps_ != nullptr) gaps_->push_back(acting_.Evaluate(acting_obs_).gap);
  if (observing) {
    const ActingValues values = acting_.Evaluate(acting_obs_);
    std::optional<int> intended;
    if (intention_known_) intended = student_.chosen();
    teacher_.ObserveDecision(AdviceContext{acting_obs_, values, intended, 0, budget_.total(),
                                           episode_, step_, student_.cached_qs()});
  }
  if (advising) {
    if (acting_pending_) acting_.Learn(acting_prev_, acting_action_, acting_reward_, &acting_obs_);
    const ActingValues values = acting_.Evaluate(acting_obs_);
    if (gaps_ != nullptr) gaps_->push_back(values.gap);
    std::optional<int> intended;
    if (intention_known_) intended = student_.chosen();
    const AdviceContext context{acting_obs_,     values,   intended, budget_.remaining(),
                                budget_.total(), episode_, step_,    student_.cached_qs()};
    consulted_step_ = consulted_episode_ = true;
    if (teacher_.ShouldAdvise(context, rng)) {
      LTT_CHECK_EQ(acting_obs_.action(values.best), student_.current().action(values.best));
      budget_.Spend();
      student_.Override(values.best);
      ++advice_this_episode_;
      if (budget_.exhausted()) finish_episode_ = episode_;
    }
    if (acting_.learning()) {
      acting_prev_.CopyFrom(acting_obs_);
      acting_action_ = student_.executed();
      acting_pending_ = true;
    }
  }
  ++step_;
  return student_.current().action(student_.executed());
}

void AdvisedStudent::AfterStep(Environment& env, double reward, Rng& rng) {
  if (EndsForLearner(env)) {
    student_.AfterStep(reward, nullptr, rng);
  } else {
    env.Observe(view_, obs_);
    student_.AfterStep(reward, &obs_, rng);
  }
  if (!consulted_step_) {
    if (Observing()) teacher_.AfterStudentStep(reward, env.terminal());
    return;
  }
  acting_reward_ = reward;
  if (env.terminal() && acting_pending_) {
    acting_.Learn(acting_prev_, acting_action_, reward, nullptr);
    acting_pending_ = false;
  }
  teacher_.AfterStudentStep(reward, env.terminal());
  if (budget_.exhausted() && !session_ended_ && !teacher_.observes_whole_run()) {
    teacher_.EndSession();
    session_ended_ = true;
  }
}

void AdvisedStudent::EndEpisode(Environment& env, bool test) {
  if (!test && (consulted_episode_ || Observing()))
    teacher_.EndStudentEpisode(env.episode_return());
}

}  // namespace ltt
