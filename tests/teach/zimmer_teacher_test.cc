// Zimmer's teacher as Zimmer built it: its defaults, its tiled state on Mountain Car's
// tiles, the teaching steps it keeps taking after the budget ran out, and the best of its
// greedy sessions kept.
#include "ltt/teach/zimmer_teacher.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ltt/learn/make_learner.h"
#include "ltt/learn/training.h"
#include "ltt/registry/registry.h"
#include "ltt/run/trial.h"
#include "ltt/teach/advised_student.h"
#include "ltt/teach/teacher_file.h"
#include "ltt/teach/teaching_run.h"
#include "train_acting.h"

namespace ltt {
namespace {

TEST(ZimmerTeacherTest, DefaultsAreZimmersOwn) {
  const LearnedTeacherConfig c = DefaultTeachingConfig(TeacherKind::kZimmer);
  EXPECT_EQ(c.value_form, TeachingValueForm::kTiled);
  EXPECT_EQ(c.params.alpha, 0.02);
  EXPECT_EQ(c.params.lambda, 0.999);
  EXPECT_EQ(c.params.gamma, 0.999);
  EXPECT_EQ(c.params.epsilon, 0.0001);
  EXPECT_EQ(c.tilings, 8);
  EXPECT_EQ(c.episode_bins, 30);
  EXPECT_EQ(c.advice_bins, 16);
  EXPECT_TRUE(c.keep_best);
}

TEST(ZimmerTeacherTest, TheTiledFormIsZimmersOnly) {
  LearnedTeacherConfig c = DefaultTeachingConfig(TeacherKind::kQTeachOff);
  c.value_form = TeachingValueForm::kTiled;
  EXPECT_THROW(MakeLearnedTeacher(c), Error);
}

struct MountainCar {
  std::shared_ptr<const Domain> domain = MakeDomain("mountain-car");
  Policy acting = examples::TrainActing(*domain, "tiles", 5, 3);

  ActingPolicy Acting() const {
    LinearQ q(static_cast<int>(acting.weights.size()), domain->StudentValueForm("tiles"));
    q.SetWeights(acting.bias, acting.weights);
    return ActingPolicy(std::move(q), 0, acting.params.gamma);
  }

  TeacherTrainingSpec Training(int sessions, int span, int budget) const {
    TeacherTrainingSpec tc;
    tc.domain = domain;
    tc.student = StudentSpec::Parse("sarsa:tiles", *domain);
    tc.kind = "zimmer";
    tc.acting = &acting;
    tc.options = DefaultTeachingConfig(TeacherKind::kZimmer);
    tc.sessions = sessions;
    tc.zimmer_span = span;
    tc.budget = budget;
    tc.intention = Intention::kKnown;
    return tc;
  }
};

TEST(ZimmerTeacherTest, TrainsOnMountainCarsTilesAndRoundTripsItsFile) {
  const MountainCar mc;
  const TeacherFile file = TrainLearnedTeacher(mc.Training(3, 3, 20), 4);
  EXPECT_TRUE(file.config.tiled());
  EXPECT_TRUE(file.config.acting_sparse);
  EXPECT_TRUE(file.config.acting_state);
  EXPECT_EQ(file.config.acting_features, 3 * 8 * 17 * 17);  // the tiles of every action
  ASSERT_EQ(static_cast<int>(file.weights.size()), file.config.num_weights());
  EXPECT_TRUE(
      std::any_of(file.weights.begin(), file.weights.end(), [](double w) { return w != 0.0; }));
  const TeacherFile back = ParseTeacherFile(FormatTeacherFile(file), "zimmer.teacher");
  EXPECT_EQ(back.weights, file.weights);
  EXPECT_EQ(back.config.tiling_seed, file.config.tiling_seed);
  EXPECT_EQ(back.config.params.epsilon, 0.0001);
  EXPECT_TRUE(back.config.keep_best);
  // and it teaches within its budget
  TrialSpec trial;
  trial.domain = mc.domain;
  trial.student = StudentSpec::Parse("sarsa:tiles", *mc.domain);
  trial.teacher = "zimmer";
  trial.acting = &mc.acting;
  trial.learned = &back;
  trial.budget = 20;
  trial.intention = Intention::kKnown;
  trial.protocol.episodes = 3;
  trial.protocol.eval_every = 0;
  const TeachingTrialResult r = RunTrial(trial, 8);
  EXPECT_LE(r.advice_used, 20);
}

// A teacher that advises whenever asked and counts what it is shown after the budget.
class CountingTeacher final : public Teacher {
 public:
  std::string name() const override { return "counting"; }
  bool observes_whole_run() const override { return true; }
  bool observes_decisions_after_budget() const override { return true; }
  bool ShouldAdvise(const AdviceContext& c, Rng& /*rng*/) override {
    EXPECT_GT(c.budget_left, 0);
    ++asked;
    return true;
  }
  void ObserveDecision(const AdviceContext& c) override {
    EXPECT_EQ(c.budget_left, 0);
    ++observed;
  }
  int asked = 0, observed = 0;
};

TEST(ZimmerTeacherTest, ATeacherThatObservesSeesEveryTrainingDecisionAfterTheBudget) {
  const MountainCar mc;
  auto env = mc.domain->MakeEnvironment({"tiles"});
  auto student = MakeRegisteredLearner("sarsa", env->ViewSize(0), mc.domain->StudentParams("sarsa"),
                                       mc.domain->StudentValueForm("tiles"));
  ActingPolicy acting = mc.Acting();
  CountingTeacher teacher;
  Budget budget(3);
  AdvisedStudent advised(*student, 0, acting, teacher, budget, false);
  Rng rng(1);
  int training_steps = 0;
  for (int e = 0; e < 2; ++e) {
    advised.set_episode(e);
    RunEpisode(*env, advised, /*test=*/false, DeriveSeed(2, static_cast<std::uint64_t>(e)), rng);
    training_steps += env->episode_steps();
  }
  const int before_test = teacher.observed;
  RunEpisode(*env, advised, /*test=*/true, 99, rng);
  EXPECT_EQ(teacher.observed, before_test);  // evaluation games reach no teacher
  EXPECT_EQ(teacher.asked, 3);
  EXPECT_EQ(teacher.observed, training_steps - 3);
}

TEST(ZimmerTeacherTest, StepsAfterTheBudgetOnlyWhileLearning) {
  LearnedTeacherConfig c = DefaultTeachingConfig(TeacherKind::kZimmer);
  c.intention_known = true;
  c.acting_features = 7;
  c.acting_sparse = false;
  c.budget = 5;
  c.horizon = 10;
  ZimmerTeacher teacher(c);
  teacher.SetTraining(false, 0.5);
  EXPECT_FALSE(teacher.observes_decisions_after_budget());
  teacher.SetTraining(true, 0.5);
  EXPECT_TRUE(teacher.observes_decisions_after_budget());
  teacher.BeginSession();
  Observation obs;
  obs.Reset(2, 7);
  for (int a = 0; a < 2; ++a) {
    obs.set_action(a, a);
    auto row = obs.mutable_features(a);
    std::fill(row.begin(), row.end(), 0.5);
  }
  ActingValues values;
  values.num_actions = 2;
  values.q = {1.0, 0.0, 0.0, 0.0};
  const AdviceContext spent{obs, values, 1, 0, 5, 2, 0};
  teacher.ObserveDecision(spent);  // the session's first step
  teacher.AfterStudentStep(-1.0, false);
  const std::vector<double> before(teacher.weights().begin(), teacher.weights().end());
  teacher.ObserveDecision(spent);  // learns from the step's -1
  const std::vector<double> after(teacher.weights().begin(), teacher.weights().end());
  EXPECT_NE(before, after);
  EXPECT_EQ(teacher.session_return(), -0.01);  // no domain: the Pac-Man measure, reward / 100
}

TEST(ZimmerTeacherTest, KeepsTheTeacherOfItsBestGreedySession) {
  const MountainCar mc;
  TeacherTrainingSpec tc = mc.Training(4, 2, 10);
  auto env = mc.domain->MakeEnvironment({"tiles"});
  LearnedTeacherConfig config = tc.options;
  config.intention_known = true;
  config.budget = 10;
  config.horizon = 2;
  config.acting_features = env->ViewSize(0);
  config.acting_sparse = true;
  ZimmerTeacher teacher(config);
  teacher.set_domain(mc.domain.get());
  ActingPolicy acting = mc.Acting();
  const StudentFactory make = [&] {
    return MakeRegisteredLearner("sarsa", env->ViewSize(0), mc.domain->StudentParams("sarsa"),
                                 mc.domain->StudentValueForm("tiles"));
  };
  const TeacherTrainingResult r = TrainTeacher(*env, make, 0, acting, teacher, tc.Setup(), 6);
  ASSERT_EQ(r.greedy_returns.size(), 4u);
  const auto best = std::max_element(r.greedy_returns.begin(), r.greedy_returns.end());
  EXPECT_EQ(r.best_greedy_return, *best);
  // the kept teacher, frozen, earns that return again on that greedy session's seeds (a
  // later session of the same return would be kept instead: ties go to the later one)
  const auto last_best =
      static_cast<int>(r.greedy_returns.rend() -
                       std::find(r.greedy_returns.rbegin(), r.greedy_returns.rend(), *best) - 1);
  teacher.SetTraining(false, 0.0);
  RunTeachingSession(*env, make, 0, acting, teacher, tc.Setup(), 2,
                     RunSeeds{GreedySessionSeed(6, last_best)});
  EXPECT_EQ(teacher.session_return(), *best);
}

}  // namespace
}  // namespace ltt
