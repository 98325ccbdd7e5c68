// Advising allocates nothing per step: a depth-feature Sarsa student taught through
// AdvisedStudent (custom-feature acting policy, a budget large enough to last) by each
// heuristic teacher, and by the learned teachers while they learn. Predictive Advising
// keeps the groups it learns from in buffers reused across episodes, so it allocates only
// when an episode outgrows every earlier one, and when it refits (once per episode).
#include <gtest/gtest.h>

#include <vector>

#include "allocation_counter.h"
#include "ltt/domains/pacman/pacman_environment.h"
#include "ltt/learn/make_learner.h"
#include "ltt/learn/policy_file.h"
#include "ltt/learn/training.h"
#include "ltt/registry/teacher_spec.h"
#include "ltt/teach/advised_student.h"
#include "ltt/teach/learned_teacher.h"

namespace ltt {
namespace {

using testing::AllocationCount;

struct Counted {
  long allocations = 0;
  long steps = 0;
  int advice = 0;
};

// Trains for `warmup` episodes, then counts the allocations of the next `episodes`.
Counted AdvisedRun(Teacher& teacher, bool intention_known, int warmup, int episodes,
                   std::vector<double>* gaps = nullptr, int budget_size = 1'000'000) {
  static const Policy policy =
      ReadPolicy(std::string(LTT_SOURCE_DIR) + "/data/policies/acting-custom-q.policy", "custom");
  auto game = std::make_shared<const Game>(Maze::A());
  PacmanEnvironment env(game, std::make_shared<StandardGhosts>(), {"depth", "custom"});
  auto student = MakeLearner("sarsa", env.ViewSize(0), LearnerParams::Defaults("sarsa"));
  LinearQ q(static_cast<int>(policy.weights.size()));
  q.SetWeights(policy.bias, policy.weights);
  ActingPolicy acting(std::move(q), 1, policy.params.gamma);
  Budget budget(budget_size);
  AdvisedStudent advised(*student, 0, acting, teacher, budget, intention_known);
  advised.set_gap_record(gaps);
  Rng rng(5);
  Counted c;
  for (int e = 0; e < warmup + episodes; ++e) {
    if (e == warmup) c.allocations = -AllocationCount();
    advised.set_episode(e);
    const EpisodeResult r = RunEpisode(env, advised, /*test=*/false,
                                       DeriveSeed(11, static_cast<std::uint64_t>(e)), rng);
    if (e >= warmup) c.steps += r.length;
  }
  c.allocations += AllocationCount();
  c.advice = budget.used();
  return c;
}

Counted AdvisedRun(const std::string& spec, bool intention_known, int warmup, int episodes) {
  const std::unique_ptr<Teacher> teacher = MakeTeacher(ParseTeacherSpec(spec));
  return AdvisedRun(*teacher, intention_known, warmup, episodes);
}

TEST(TeachingNoAllocationTest, HeuristicTeachersAllocateNothingPerStep) {
  for (const auto& [spec, known] : std::vector<std::pair<std::string, bool>>{
           {"every:n=4", false}, {"importance:t=20", false}, {"mistake:t=20", true}}) {
    const Counted c = AdvisedRun(spec, known, 2, 20);
    EXPECT_EQ(c.allocations, 0) << spec << ": " << c.allocations << " allocations in " << c.steps
                                << " steps";
    EXPECT_GT(c.steps, 1000) << spec;
    EXPECT_GT(c.advice, 0) << spec << " never advised: the run does not test advising";
  }
}

// ltt gaps: recording the gap of every training decision into a vector with room for them
// allocates nothing either, while the budget lasts and once it is spent.
TEST(TeachingNoAllocationTest, RecordingGapsAllocatesNothingPerStep) {
  for (const int budget : {1'000'000, 10}) {
    const std::unique_ptr<Teacher> teacher = MakeTeacher(ParseTeacherSpec("importance:t=20"));
    std::vector<double> gaps;
    gaps.reserve(1 << 20);
    const Counted c = AdvisedRun(*teacher, false, 2, 20, &gaps, budget);
    EXPECT_EQ(c.allocations, 0) << "budget " << budget << ": " << c.allocations
                                << " allocations in " << c.steps << " steps";
    EXPECT_GT(c.steps, 1000);
    EXPECT_GT(static_cast<long>(gaps.size()), c.steps) << "the warm-up's decisions as well";
  }
}

TEST(TeachingNoAllocationTest, LearnedTeachersWhileTheyLearn) {
  for (const TeacherKind kind :
       {TeacherKind::kQTeachOff, TeacherKind::kQTeachOn, TeacherKind::kZimmer}) {
    LearnedTeacherConfig config;
    config.kind = kind;
    config.intention_known = kind != TeacherKind::kQTeachOff;
    config.budget = 1'000'000;
    const std::unique_ptr<LearnedTeacher> teacher_owner = MakeLearnedTeacher(config);
    LearnedTeacher& teacher = *teacher_owner;
    teacher.SetTraining(true, 0.3);  // exploring and learning: the path of train-teacher
    teacher.BeginSession();
    const Counted c = AdvisedRun(teacher, config.intention_known, 2, 20);
    EXPECT_EQ(c.allocations, 0) << teacher.name() << ": " << c.allocations << " allocations in "
                                << c.steps << " steps";
    EXPECT_GT(c.steps, 1000) << teacher.name();
    EXPECT_GT(c.advice, 0) << teacher.name();
  }
}

// With each kind's training defaults (Q-Teaching's afterstate value, Zimmer's tiled Sarsa)
// and a budget that runs out, so Zimmer's teaching steps after the budget are counted too.
TEST(TeachingNoAllocationTest, LearnedTeachersWithTheirTrainingDefaults) {
  for (const TeacherKind kind :
       {TeacherKind::kQTeachOff, TeacherKind::kQTeachOn, TeacherKind::kZimmer}) {
    LearnedTeacherConfig config = DefaultTeachingConfig(kind);
    if (config.gap_scale == kAutoGapScale) config.gap_scale = 100;  // measured by training
    config.intention_known = kind != TeacherKind::kQTeachOff;
    config.budget = 50;
    const std::unique_ptr<LearnedTeacher> teacher = MakeLearnedTeacher(config);
    teacher->SetTraining(true, 0.3);
    teacher->BeginSession();
    const Counted c = AdvisedRun(*teacher, config.intention_known, 2, 20, nullptr, 50);
    EXPECT_EQ(c.allocations, 0) << teacher->name() << ": " << c.allocations << " allocations in "
                                << c.steps << " steps";
    EXPECT_GT(c.steps, 1000) << teacher->name();
  }
}

TEST(TeachingNoAllocationTest, PredictiveAdvisingReusesItsBuffers) {
  const int episodes = 20;
  const Counted c = AdvisedRun("predictive:t=20", true, 5, episodes);
  RecordProperty("allocations", std::to_string(c.allocations));
  RecordProperty("steps", std::to_string(c.steps));
  // per episode at most a refit's growth and the groups' growth past the longest episode
  // (each buffer doubles, so that is rare); before buffers were reused it was ~2 per step
  EXPECT_LE(c.allocations, 2 * episodes)
      << c.allocations << " allocations in " << c.steps << " steps";
  EXPECT_GT(c.steps, 1000);
  EXPECT_GT(c.advice, 0);
}

}  // namespace
}  // namespace ltt
