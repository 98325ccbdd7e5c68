#include "ltt/teach/advised_student.h"

namespace ltt {

AdvisedStudent::AdvisedStudent(Learner& student, int student_view, ActingPolicy& acting,
                               Teacher& teacher, Budget& budget, bool intention_known)
    : student_(student),
      view_(student_view),
      acting_(acting),
      session_(teacher, budget, intention_known) {}

void AdvisedStudent::StopTeaching() { session_.Stop(); }

void AdvisedStudent::StartEpisode(Environment& env, bool test, Rng& rng) {
  test_ = test;
  acting_pending_ = false;
  env.Observe(view_, obs_);
  student_.StartEpisode(obs_, test, rng);
  session_.BeginEpisode(episode_, test);
}

int AdvisedStudent::Act(Environment& env, Rng& rng) {
  const AdvisingSession::Role role = session_.NextDecision();
  const bool advising = role == AdvisingSession::Role::kAsk;
  if (role != AdvisingSession::Role::kNone || (!test_ && gaps_ != nullptr)) {
    // the acting policy's view is computed only while the teacher sees the decision (or the
    // gaps are recorded), and not at all when it is the student's own view (the student has
    // just extracted it)
    if (acting_.view() == view_)
      acting_obs_.CopyFrom(student_.current());
    else
      env.Observe(acting_.view(), acting_obs_);
    LTT_DCHECK(acting_obs_.num_actions() == student_.current().num_actions());
  }
  if (!advising && !test_ && gaps_ != nullptr) gaps_->push_back(acting_.Evaluate(acting_obs_).gap);
  if (role != AdvisingSession::Role::kNone) {
    if (advising && acting_pending_)
      acting_.Learn(acting_prev_, acting_action_, acting_reward_, &acting_obs_);
    const ActingValues values = acting_.Evaluate(acting_obs_);
    if (advising && gaps_ != nullptr) gaps_->push_back(values.gap);
    std::optional<int> intended;
    if (session_.intention_known()) intended = student_.chosen();
    if (session_.Decide(acting_obs_, values, intended, student_.cached_qs(), rng)) {
      LTT_CHECK_EQ(acting_obs_.action(values.best), student_.current().action(values.best));
      student_.Override(values.best);
    }
    session_.Executed(student_.executed());
    if (advising && acting_.learning()) {
      acting_prev_.CopyFrom(acting_obs_);
      acting_action_ = student_.executed();
      acting_pending_ = true;
    }
  }
  return student_.current().action(student_.executed());
}

void AdvisedStudent::AfterStep(Environment& env, double reward, Rng& rng) {
  if (EndsForLearner(env)) {
    student_.AfterStep(reward, nullptr, rng);
  } else {
    env.Observe(view_, obs_);
    student_.AfterStep(reward, &obs_, rng);
  }
  if (session_.asked_this_step()) {
    acting_reward_ = reward;
    if (env.terminal() && acting_pending_) {
      acting_.Learn(acting_prev_, acting_action_, reward, nullptr);
      acting_pending_ = false;
    }
  }
  session_.AfterStep(reward, env.terminal());
}

void AdvisedStudent::EndEpisode(Environment& env, bool /*test*/) {
  session_.EndEpisode(env.episode_return());
}

}  // namespace ltt
