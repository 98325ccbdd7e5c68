// The plan: every job once, in stage order, with seeds that pair the arms of a trial index,
// and shards that split the trials exactly while each keeps every prerequisite.
#include "ltt/run/plan.h"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <tuple>

#include "ltt/core/error.h"
#include "ltt/run/job_runner.h"
#include "run_test_util.h"

namespace ltt {
namespace {

using testing::ErrorOf;
using testing::LoadText;
using testing::ShippedPolicyPath;
using testing::TempDir;

// 3 + 1 acting instances, one learned teacher, 3 arms of 4 trials.
std::string PlanText() {
  return "[experiment]\nname = \"plan\"\nseed = 7\ntrials = 4\n"
         "[[acting]]\nname = \"trained\"\ncount = 3\n"
         "[[acting]]\nname = \"given\"\nfile = \"" +
         ShippedPolicyPath() +
         "\"\ncount = 5\n"
         "[[teacher]]\nname = \"off\"\nacting = \"given\"\n"
         "[[arm]]\nname = \"none\"\n"
         "[[arm]]\nname = \"every\"\nteacher = \"every:n=4\"\nacting = "
         "\"trained\"\nacting_per_trial = true\n"
         "[[arm]]\nname = \"learned\"\nteacher = \"qteach-off\"\nacting = \"given\"\nlearned = "
         "\"off\"\n";
}

using Key = std::pair<std::string, int>;

std::map<Key, Job> ByKey(const std::vector<Job>& jobs) {
  std::map<Key, Job> out;
  for (const Job& j : jobs)
    EXPECT_TRUE(out.emplace(Key{j.arm, j.trial}, j).second) << j.arm << " #" << j.trial;
  return out;
}

TEST(PlanTest, CountsAndOrderPerStage) {
  TempDir dir;
  const ExperimentConfig c = LoadText(dir, PlanText());
  const std::vector<Job> jobs = PlanJobs(c);
  int count[kStages] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    ++count[static_cast<int>(jobs[i].kind)];
    if (i > 0) {
      EXPECT_LE(jobs[i - 1].kind, jobs[i].kind) << "stages run in order";
    }
  }
  EXPECT_EQ(count[0], 4) << "3 trained instances and one given policy (its count is ignored)";
  EXPECT_EQ(count[1], 0) << "no [[acting]] selects the best";
  EXPECT_EQ(count[2], 1);
  EXPECT_EQ(count[3], 12);
  const std::map<Key, Job> by = ByKey(jobs);  // also: no (arm, trial) twice
  EXPECT_EQ(by.size(), jobs.size());
  for (int i = 0; i < 3; ++i) EXPECT_EQ(by.count({"acting/trained", i}), 1u);
  EXPECT_EQ(by.count({"acting/given", 0}), 1u);
  EXPECT_EQ(by.count({"teacher/off", 0}), 1u);
  EXPECT_EQ(by.at({"every", 3}).block, 1);
  EXPECT_EQ(by.at({"acting/given", 0}).block, 1);
}

TEST(PlanTest, SelectBestAddsOneSelectionJobAndItsUsersReadTheSelectedPolicy) {
  TempDir dir;
  const ExperimentConfig each = LoadText(dir, PlanText());
  const ExperimentConfig c = LoadText(
      dir, PlanText(), "", {"acting.trained.select=best", "arm.every.acting_per_trial=false"});
  const std::vector<Job> jobs = PlanJobs(c);
  ASSERT_EQ(jobs.size(), PlanJobs(each).size() + 1);
  const Job& select = jobs[4];
  EXPECT_EQ(select.kind, JobKind::kSelect);
  EXPECT_EQ(select.arm, "select/trained");
  EXPECT_EQ(select.trial, 0);
  EXPECT_EQ(c.acting[static_cast<std::size_t>(select.block)].name, "trained");
  EXPECT_EQ(SelectedActingArtifact("trained"), "acting/trained#best");
  EXPECT_EQ(ActingInput(c, "trained", 2), "acting/trained#best");
  EXPECT_EQ(ActingInput(c, "given", 0), "acting/given#0");
  EXPECT_EQ(ActingInput(each, "trained", 2), "acting/trained#2");
  // the instances keep their seeds: selecting changes which one is used, not what they are
  for (int i = 0; i < 4; ++i)
    EXPECT_EQ(jobs[static_cast<std::size_t>(i)].seed,
              PlanJobs(each)[static_cast<std::size_t>(i)].seed);
  EXPECT_EQ(ActingSeed(c, c.acting[0], 1), jobs[1].seed);
}

TEST(PlanTest, TrialSeedsArePairedAcrossArmsAndDifferAcrossTrials) {
  TempDir dir;
  const ExperimentConfig c = LoadText(dir, PlanText());
  const std::map<Key, Job> by = ByKey(PlanJobs(c));
  std::set<std::uint64_t> trial_seeds;
  for (int t = 0; t < c.trials; ++t) {
    const std::uint64_t seed = by.at({"none", t}).seed;
    EXPECT_EQ(by.at({"every", t}).seed, seed) << "trial " << t;
    EXPECT_EQ(by.at({"learned", t}).seed, seed) << "trial " << t;
    trial_seeds.insert(seed);
  }
  EXPECT_EQ(trial_seeds.size(), 4u);
  std::set<std::uint64_t> acting_seeds;
  for (int i = 0; i < 3; ++i) acting_seeds.insert(by.at({"acting/trained", i}).seed);
  EXPECT_EQ(acting_seeds.size(), 3u) << "independent instances";

  // pairing survives changing the set of arms, and the experiment seed moves everything
  const ExperimentConfig fewer = LoadText(dir,
                                          "[experiment]\nname = \"plan\"\nseed = 7\ntrials = 4\n"
                                          "[[arm]]\nname = \"other\"\n");
  const std::map<Key, Job> few = ByKey(PlanJobs(fewer));
  const ExperimentConfig reseeded = LoadText(dir, PlanText(), "", {"experiment.seed=8"});
  const std::map<Key, Job> re = ByKey(PlanJobs(reseeded));
  for (int t = 0; t < 4; ++t) {
    EXPECT_EQ(few.at({"other", t}).seed, by.at({"none", t}).seed);
    EXPECT_NE(re.at({"none", t}).seed, by.at({"none", t}).seed);
  }
  EXPECT_NE(re.at({"acting/trained", 0}).seed, by.at({"acting/trained", 0}).seed);
}

TEST(PlanTest, ActingInstancePerTrialWrapsAround) {
  TempDir dir;
  const ExperimentConfig c = LoadText(dir, PlanText());
  EXPECT_EQ(ActingInstanceOf(c, c.arms[1], 1), 1);
  EXPECT_EQ(ActingInstanceOf(c, c.arms[1], 4), 1);
  EXPECT_EQ(ActingInstanceOf(c, c.arms[1], 5), 2);
  EXPECT_EQ(ActingInstanceOf(c, c.arms[2], 3), 0) << "not per trial: always instance 0";
  EXPECT_EQ(ActingArtifact("trained", 2), "acting/trained#2");
  EXPECT_EQ(TeacherArtifact("off"), "teacher/off");
}

TEST(PlanTest, ShardsPartitionTrialsAndEachKeepsThePrerequisites) {
  TempDir dir;
  const ExperimentConfig c = LoadText(dir, PlanText());
  const std::vector<Job> all = PlanJobs(c);
  std::map<Key, Job> prerequisites, trials;
  for (const Job& j : all)
    (j.kind == JobKind::kTrial ? trials : prerequisites).emplace(Key{j.arm, j.trial}, j);
  for (int n = 1; n <= 5; ++n) {
    std::map<Key, int> owner;
    for (int i = 0; i < n; ++i) {
      int shard_prerequisites = 0;
      for (const Job& j : PlanJobs(c, Shard{i, n})) {
        const Key key{j.arm, j.trial};
        if (j.kind != JobKind::kTrial) {
          ++shard_prerequisites;
          EXPECT_EQ(j.seed, prerequisites.at(key).seed);
          continue;
        }
        EXPECT_TRUE(owner.emplace(key, i).second)
            << j.arm << " #" << j.trial << " in two shards of " << n;
        EXPECT_EQ(j.seed, trials.at(key).seed) << "a shard does not change seeds";
      }
      EXPECT_EQ(shard_prerequisites, 5) << "shard " << i << "/" << n;
    }
    EXPECT_EQ(owner.size(), trials.size()) << "every trial in some shard of " << n;
  }
  // 12 trial jobs in 5 shards: 3, 3, 2, 2, 2
  EXPECT_EQ(PlanJobs(c, Shard{0, 5}).size(), 5u + 3u);
  EXPECT_EQ(PlanJobs(c, Shard{4, 5}).size(), 5u + 2u);
}

TEST(PlanTest, ShardParse) {
  const Shard a = Shard::Parse("0/1");
  EXPECT_EQ(std::tie(a.index, a.count), std::make_tuple(0, 1));
  const Shard b = Shard::Parse("3/4");
  EXPECT_EQ(std::tie(b.index, b.count), std::make_tuple(3, 4));
  for (const char* bad : {"2/2", "-1/2", "1/0", "1/-2", "a/2", "1/", "/2", "1", "", "1/2x", " 1/2",
                          "+1/2", "1/ 2", "0/99999999999"})
    EXPECT_EQ(ErrorOf([&] { Shard::Parse(bad); }),
              std::string("--shard '") + bad + "': expected i/N with 0 <= i < N (e.g. 0/4)");
}

TEST(PlanTest, JobInputsNameThePrerequisiteArtifacts) {
  TempDir dir;
  const ExperimentConfig c = LoadText(dir, PlanText());
  const std::map<Key, Job> by = ByKey(PlanJobs(c));
  EXPECT_TRUE(JobInputs(c, by.at({"none", 0})).empty());
  EXPECT_TRUE(JobInputs(c, by.at({"acting/trained", 1})).empty());
  EXPECT_EQ(JobInputs(c, by.at({"every", 2})), std::vector<std::string>{"acting/trained#2"});
  EXPECT_EQ(JobInputs(c, by.at({"learned", 2})),
            (std::vector<std::string>{"acting/given#0", "teacher/off"}));
  EXPECT_EQ(JobInputs(c, by.at({"teacher/off", 0})), std::vector<std::string>{"acting/given#0"});
}

}  // namespace
}  // namespace ltt
