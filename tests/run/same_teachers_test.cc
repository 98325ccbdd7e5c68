// experiments/advice-quality.toml trains the six teachers of experiments/teachers.toml again:
// its figure "RLearning" must be about the teachers of table "teacherperf". A job is a pure
// function of its settings and seed, so equal acting jobs (seed, settings, rules) at every
// scale mean the same teacher policies, bit for bit.
#include <gtest/gtest.h>

#include <string>

#include "ltt/learn/learner_param_schema.h"
#include "ltt/run/experiment_config.h"
#include "ltt/run/plan.h"

namespace ltt {
namespace {

std::string Experiment(const std::string& name) {
  return std::string(LTT_SOURCE_DIR) + "/experiments/" + name + ".toml";
}

TEST(SameTeachersTest, AdviceQualityTrainsTheTeachersOfTableTeacherperf) {
  for (const std::string scale : {"", "quick", "tiny"}) {
    SCOPED_TRACE("scale '" + scale + "'");
    const ExperimentConfig table = LoadExperiment(Experiment("teachers"), scale);
    const ExperimentConfig figure = LoadExperiment(Experiment("advice-quality"), scale);
    EXPECT_EQ(table.rules, figure.rules);
    ASSERT_EQ(table.acting.size(), 6u);
    ASSERT_EQ(figure.acting.size(), table.acting.size());
    for (std::size_t i = 0; i < table.acting.size(); ++i) {
      const ActingBlock &a = table.acting[i], &b = figure.acting[i];
      SCOPED_TRACE(a.name);
      EXPECT_EQ(a.name, b.name);
      EXPECT_TRUE(a.file.empty() && b.file.empty());
      EXPECT_EQ(a.learner, b.learner);
      EXPECT_EQ(a.features, b.features);
      EXPECT_EQ(a.episodes, b.episodes);
      EXPECT_EQ(a.count, b.count);
      EXPECT_EQ(a.eval_games, b.eval_games);
      for (const LearnerParamField& f : LearnerParamFields())
        EXPECT_EQ(a.params.*f.member, b.params.*f.member) << f.key;
    }
    // the acting jobs (stage 0) carry the same seeds
    const auto table_jobs = PlanJobs(table), figure_jobs = PlanJobs(figure);
    std::size_t compared = 0;
    for (const Job& j : table_jobs) {
      if (j.kind != JobKind::kActing) continue;
      bool found = false;
      for (const Job& k : figure_jobs)
        if (k.kind == JobKind::kActing && k.arm == j.arm && k.trial == j.trial) {
          EXPECT_EQ(j.seed, k.seed) << j.arm;
          found = true;
        }
      EXPECT_TRUE(found) << j.arm;
      ++compared;
    }
    EXPECT_EQ(compared, 6u);
  }
}

// at the paper's sizes the teachers are evaluated on 500 games in both files
TEST(SameTeachersTest, FullScaleEvaluatesOn500Games) {
  for (const ActingBlock& a : LoadExperiment(Experiment("advice-quality")).acting)
    EXPECT_EQ(a.eval_games, 500) << a.name;
}

}  // namespace
}  // namespace ltt
