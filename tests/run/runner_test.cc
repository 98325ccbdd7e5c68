// Running experiments into stores: results do not depend on threads or shards, a second run
// resumes (skipping what is done, retrying what failed), and another config's store is refused.
#include "ltt/run/runner.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "ltt/core/distribution.h"
#include "ltt/core/error.h"
#include "ltt/domains/pacman/pacman_environment.h"
#include "ltt/learn/make_learner.h"
#include "ltt/learn/policy_file.h"
#include "ltt/learn/training.h"
#include "ltt/run/job_runner.h"
#include "ltt/store/merge.h"
#include "ltt/store/result_store.h"
#include "run_test_util.h"

namespace ltt {
namespace {

using testing::Artifacts;
using testing::ErrorOf;
using testing::LoadText;
using testing::ReadBytes;
using testing::RecordsWithoutSeconds;
using testing::ShippedPolicyPath;
using testing::TempDir;
using testing::WriteFile;

// Every stage at tiny sizes: two trained acting instances, a given one, a learned teacher,
// and arms without advice, with per-trial heuristic advice, and with the learned teacher.
std::string EngineText() {
  return "[experiment]\nname = \"engine\"\nseed = 11\ntrials = 3\n"
         "[protocol]\nepisodes = 3\neval_every = 3\neval_games = 2\n"
         "[[acting]]\nname = \"trained\"\ncount = 2\nepisodes = 3\neval_games = 2\n"
         "[[acting]]\nname = \"given\"\nfile = \"" +
         ShippedPolicyPath() +
         "\"\neval_games = 2\n"
         "[[teacher]]\nname = \"off\"\nacting = \"given\"\nsessions = 2\nhorizon = 3\nspan = "
         "3\nbudget = 20\n"
         "[[arm]]\nname = \"none\"\n"
         "[[arm]]\nname = \"every\"\nteacher = \"every:n=4\"\nacting = "
         "\"trained\"\nacting_per_trial = true\n"
         "budget = 20\n"
         "[[arm]]\nname = \"learned\"\nteacher = \"qteach-off\"\nacting = \"given\"\nlearned = "
         "\"off\"\nbudget = 20\n";
}
constexpr int kEngineJobs = 3 + 1 + 9;

RunSummary RunInto(const ExperimentConfig& c, const std::string& store, int jobs = 1,
                   Shard shard = {}) {
  RunOptions o;
  o.store_path = store;
  o.jobs = jobs;
  o.shard = shard;
  return RunExperiment(c, o);
}

TEST(RunnerTest, OneOrTwoThreadsGiveTheSameStore) {
  TempDir dir;
  const ExperimentConfig c = LoadText(dir, EngineText());
  const RunSummary one = RunInto(c, dir.File("one.db"), 1);
  const RunSummary two = RunInto(c, dir.File("two.db"), 2);
  for (const RunSummary& s : {one, two}) {
    EXPECT_EQ(s.planned, kEngineJobs);
    EXPECT_EQ(s.ran, kEngineJobs);
    EXPECT_EQ(s.skipped, 0);
    EXPECT_EQ(s.failed, 0) << (s.errors.empty() ? "" : s.errors[0]);
  }
  const std::vector<TrialRecord> records = RecordsWithoutSeconds(dir.File("one.db"));
  ASSERT_EQ(records.size(), static_cast<std::size_t>(kEngineJobs));
  EXPECT_EQ(records, RecordsWithoutSeconds(dir.File("two.db")));
  const auto artifacts = Artifacts(dir.File("one.db"));
  EXPECT_EQ(artifacts, Artifacts(dir.File("two.db")));
  std::vector<std::string> names;
  for (const auto& [name, text] : artifacts) {
    names.push_back(name);
    EXPECT_FALSE(text.empty()) << name;
  }
  EXPECT_EQ(names, (std::vector<std::string>{"acting/given#0", "acting/trained#0",
                                             "acting/trained#1", "teacher/off"}));

  const ResultStore store = ResultStore::OpenReadOnly(dir.File("one.db"));
  EXPECT_EQ(store.manifest().config_hash, c.hash);
  EXPECT_EQ(store.manifest().config_text, c.resolved_text);
  // what each kind of job leaves behind
  const TrialRecord acting = store.Get("acting/trained", 1).value();
  EXPECT_EQ(acting.summary.at("kind"), "acting");
  EXPECT_EQ(acting.summary.at("group"), "trained");
  EXPECT_EQ(acting.summary.at("index"), 1);
  EXPECT_EQ(acting.episodes.size(), 3u) << "its training episodes";
  EXPECT_TRUE(store.Get("acting/given", 0)->episodes.empty()) << "a given policy is not trained";
  EXPECT_EQ(store.Get("teacher/off", 0)->summary.at("teacher_kind"), "qteach-off");
  const TrialRecord trial = store.Get("every", 1).value();
  EXPECT_EQ(trial.summary.at("kind"), "trial");
  EXPECT_EQ(trial.summary.at("acting_instance"), 1);
  EXPECT_EQ(trial.episodes.size(), 3u);
  ASSERT_EQ(trial.curve.size(), 2u) << "before training and after episode 3";
  EXPECT_EQ(trial.curve.back().episodes, 3);
  EXPECT_EQ(trial.seed, store.Get("none", 1)->seed) << "paired";
  EXPECT_GT(trial.seconds, 0.0);
}

TEST(RunnerTest, MergedShardsEqualOneRun) {
  TempDir dir;
  const ExperimentConfig c = LoadText(dir, EngineText());
  RunInto(c, dir.File("single.db"), 2);
  const RunSummary s0 = RunInto(c, dir.File("s0.db"), 1, Shard{0, 2});
  const RunSummary s1 = RunInto(c, dir.File("s1.db"), 2, Shard{1, 2});
  EXPECT_EQ(s0.planned, 4 + 5);
  EXPECT_EQ(s1.planned, 4 + 4);
  EXPECT_EQ(s0.failed + s1.failed, 0);
  // shard 1 keeps the prerequisites' artifacts for its trials but leaves their records to shard 0
  EXPECT_EQ(Artifacts(dir.File("s1.db")), Artifacts(dir.File("single.db")));
  EXPECT_FALSE(ResultStore::OpenReadOnly(dir.File("s1.db")).Get("acting/trained", 0).has_value());
  const RunSummary again = RunInto(c, dir.File("s1.db"), 2, Shard{1, 2});
  EXPECT_EQ(again.skipped, again.planned) << "its prerequisites count as done by their artifacts";
  EXPECT_EQ(again.ran, 0);

  MergeStores(dir.File("merged.db"), {dir.File("s1.db"), dir.File("s0.db")});
  EXPECT_EQ(RecordsWithoutSeconds(dir.File("merged.db")),
            RecordsWithoutSeconds(dir.File("single.db")));
  EXPECT_EQ(Artifacts(dir.File("merged.db")), Artifacts(dir.File("single.db")));
  EXPECT_EQ(ResultStore::OpenReadOnly(dir.File("merged.db")).manifest().config_hash, c.hash);
}

TEST(RunnerTest, SecondRunSkipsEverythingAndChangesNothing) {
  TempDir dir;
  const ExperimentConfig c = LoadText(dir, EngineText());
  const std::string path = dir.File("s.db");
  RunInto(c, path, 2);
  const std::vector<TrialRecord> before = ResultStore::OpenReadOnly(path).Load();
  const auto artifacts = Artifacts(path);
  int progress_calls = 0;
  RunOptions o;
  o.store_path = path;
  o.jobs = 2;
  o.progress = [&](int, int, const TrialRecord&) { ++progress_calls; };
  const RunSummary s = RunExperiment(c, o);
  EXPECT_EQ(s.planned, kEngineJobs);
  EXPECT_EQ(s.skipped, kEngineJobs);
  EXPECT_EQ(s.ran, 0);
  EXPECT_EQ(progress_calls, 0);
  EXPECT_EQ(ResultStore::OpenReadOnly(path).Load(), before)
      << "seconds included: nothing was redone";
  EXPECT_EQ(Artifacts(path), artifacts);
}

TEST(RunnerTest, StoreOfAnotherConfigIsRefusedAndLeftAlone) {
  TempDir dir;
  const std::string path = dir.File("s.db");
  RunInto(LoadText(dir, EngineText(), "", {"experiment.trials=1"}), path);
  const std::string bytes = ReadBytes(path);
  const ExperimentConfig other = LoadText(dir, EngineText(), "", {"experiment.trials=2"});
  const std::string message = ErrorOf([&] { RunInto(other, path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("config"), std::string::npos) << message;
  EXPECT_EQ(ReadBytes(path), bytes);
  EXPECT_EQ(ErrorOf([&] { RunInto(other, path, 0); }), "--jobs 0: expected >= 1");
}

TEST(RunnerTest, FailedRecordsAreRetried) {
  TempDir dir;
  const ExperimentConfig c = LoadText(dir, EngineText());
  RunInto(c, dir.File("clean.db"));
  const std::string path = dir.File("s.db");
  {
    // as if an earlier run had failed these: a trial, and an acting instance others need
    Manifest m;
    m.config_text = c.resolved_text;
    m.config_hash = c.hash;
    ResultStore store = ResultStore::Open(path, m);
    for (const auto& [arm, trial] :
         std::vector<std::pair<std::string, int>>{{"none", 1}, {"acting/trained", 1}}) {
      TrialRecord failed;
      failed.arm = arm;
      failed.trial = trial;
      failed.failed = true;
      failed.error = "out of memory";
      store.Put(failed);
    }
  }
  const RunSummary s = RunInto(c, path, 2);
  EXPECT_EQ(s.skipped, 0);
  EXPECT_EQ(s.ran, kEngineJobs);
  EXPECT_EQ(s.failed, 0);
  EXPECT_EQ(RecordsWithoutSeconds(path), RecordsWithoutSeconds(dir.File("clean.db")));
  EXPECT_EQ(Artifacts(path), Artifacts(dir.File("clean.db")));
}

TEST(RunnerTest, DivergingTrialsAreStoredAsFailedAndRunAgain) {
  TempDir dir;
  // alpha 1 blows the weights up in the first episode
  const ExperimentConfig c =
      LoadText(dir,
               "[experiment]\nname = \"div\"\ntrials = 2\n"
               "[protocol]\nepisodes = 2\neval_every = 2\neval_games = 1\n"
               "[[arm]]\nname = \"wild\"\nstudent = \"sarsa:custom:alpha=1\"\n"
               "[[arm]]\nname = \"tame\"\nstudent = \"sarsa:custom\"\n");
  const std::string path = dir.File("s.db");
  const RunSummary first = RunInto(c, path, 2);
  EXPECT_EQ(first.ran, 4);
  EXPECT_EQ(first.failed, 2);
  ASSERT_EQ(first.errors.size(), 2u);
  EXPECT_NE(first.errors[0].find("a weight became NaN or infinite in episode 1"), std::string::npos)
      << first.errors[0];
  const ResultStore store = ResultStore::OpenReadOnly(path);
  EXPECT_TRUE(store.Get("wild", 0)->failed);
  EXPECT_NE(store.Get("wild", 0)->error.find("of arm wild"), std::string::npos);
  EXPECT_FALSE(store.Has("wild", 1));
  EXPECT_TRUE(store.Has("tame", 1));

  const RunSummary second = RunInto(c, path, 1);
  EXPECT_EQ(second.skipped, 2) << "the tame arm is done";
  EXPECT_EQ(second.ran, 2) << "the failed trials are tried again";
  EXPECT_EQ(second.failed, 2);
  EXPECT_EQ(ResultStore::OpenReadOnly(path).Load().size(), 4u)
      << "a retried failure replaces the old one";
}

TEST(RunnerTest, AFailedPrerequisiteFailsOnlyItsDependents) {
  TempDir dir;
  // a policy file is checked when the experiment is loaded; one that then fails in its job
  // (here: its text spoiled after loading) is what a prerequisite failing at run time is
  WriteFile(dir, "broken.policy",
            "ltt-policy 1\nfeatures custom\nbias 0\nweights 7\n1\n2\n3\n4\n5\n6\n7\nend\n");
  ExperimentConfig c =
      LoadText(dir,
               "[experiment]\nname = \"pre\"\ntrials = 2\n"
               "[protocol]\nepisodes = 2\neval_every = 2\neval_games = 1\n"
               "[[acting]]\nname = \"broken\"\nfile = \"broken.policy\"\n"
               "[[arm]]\nname = \"none\"\n"
               "[[arm]]\nname = \"early\"\nteacher = \"early\"\nacting = \"broken\"\n");
  c.acting[0].file_text = "ltt-policy 1\nfeatures custom\nweights 7\n1\n";
  const std::string path = dir.File("s.db");
  const RunSummary s = RunInto(c, path, 2);
  EXPECT_EQ(s.ran, 5);
  EXPECT_EQ(s.failed, 3);
  const ResultStore store = ResultStore::OpenReadOnly(path);
  EXPECT_TRUE(store.Get("acting/broken", 0)->failed);
  EXPECT_EQ(store.Get("acting/broken", 0)->summary.at("kind"), "acting");
  EXPECT_FALSE(store.GetArtifact("acting/broken#0").has_value())
      << "a failed job leaves no artifact";
  EXPECT_EQ(store.Get("early", 1)->error,
            "needs acting/broken#0, which is not available (did its job fail?)");
  EXPECT_TRUE(store.Has("none", 0));
  EXPECT_TRUE(store.Has("none", 1));
}

// The acting records carry the gap distribution of the states their own greedy games visit,
// the same as an evaluation of the stored policy with the job's seed gives.
TEST(RunnerTest, ActingRecordsCarryGapStatistics) {
  TempDir dir;
  const ExperimentConfig c = LoadText(dir, EngineText());
  const std::string path = dir.File("s.db");
  RunInto(c, path, 2);
  const ResultStore store = ResultStore::OpenReadOnly(path);
  for (const auto& [arm, trial] : std::vector<std::pair<std::string, int>>{
           {"acting/given", 0}, {"acting/trained", 0}, {"acting/trained", 1}}) {
    const TrialRecord r = store.Get(arm, trial).value();
    for (const char* key : {"gap_p50", "gap_p90", "gap_share_100", "gap_share_200"})
      ASSERT_TRUE(r.summary.contains(key)) << arm << " " << key;
    const double p50 = r.summary.at("gap_p50"), p90 = r.summary.at("gap_p90");
    const double s100 = r.summary.at("gap_share_100"), s200 = r.summary.at("gap_share_200");
    EXPECT_LE(0.0, p50);
    EXPECT_LE(p50, p90);
    EXPECT_LE(0.0, s200);
    EXPECT_LE(s200, s100);
    EXPECT_LE(s100, 1.0);
    // recomputed from the stored policy, with the evaluation seed of the job
    const std::string name = ActingArtifact(arm.substr(7), trial);
    const Policy policy = ParsePolicy(*store.GetArtifact(name), name);
    PacmanEnvironment env(std::make_shared<const Game>(Maze::A()),
                          std::make_shared<StandardGhosts>(), {policy.features});
    auto learner = MakeLearner(policy.algorithm == "unknown" ? "q" : policy.algorithm,
                               env.ViewSize(0), policy.params);
    policy.ApplyTo(*learner);
    std::vector<double> gaps;
    Evaluate(env, *learner, 0, 2, DeriveSeed(r.seed, 0, 40), &gaps);
    const std::vector<double> p = {0.5, 0.9}, t = {100, 200};
    const Distribution d = Describe(gaps, p, t);
    EXPECT_GT(d.count, 0);
    EXPECT_DOUBLE_EQ(p50, d.quantiles[0]) << arm;
    EXPECT_DOUBLE_EQ(p90, d.quantiles[1]) << arm;
    EXPECT_DOUBLE_EQ(s100, d.shares[0]) << arm;
    EXPECT_DOUBLE_EQ(s200, d.shares[1]) << arm;
  }
  // the shipped policy's own games have large gaps, an untrained one's are small
  EXPECT_GT(store.Get("acting/given", 0)->summary.at("gap_p90").get<double>(), 10.0);
}

// select = "best": three instances, one selection job, and every user gets the instance with
// the highest stored evaluation mean.
std::string SelectText() {
  return "[experiment]\nname = \"select\"\nseed = 5\ntrials = 3\n"
         "[protocol]\nepisodes = 2\neval_every = 2\neval_games = 1\n"
         "[[acting]]\nname = \"q\"\ncount = 3\nepisodes = 4\neval_games = 3\nselect = \"best\"\n"
         "[[acting]]\nname = \"each\"\ncount = 2\nepisodes = 2\neval_games = 1\n"
         "[[teacher]]\nname = \"off\"\nacting = \"q\"\nsessions = 2\nhorizon = 2\nspan = 2\n"
         "budget = 10\n"
         "[[arm]]\nname = \"none\"\n"
         "[[arm]]\nname = \"early\"\nteacher = \"early\"\nacting = \"q\"\nbudget = 10\n"
         "[[arm]]\nname = \"learned\"\nteacher = \"qteach-off\"\nacting = \"q\"\nlearned = "
         "\"off\"\nbudget = 10\n";
}
constexpr int kSelectJobs = 3 + 2 + 1 + 1 + 9;

TEST(RunnerTest, SelectBestGivesEveryUserTheInstanceWithTheHighestMean) {
  TempDir dir;
  const ExperimentConfig c = LoadText(dir, SelectText());
  const std::vector<Job> plan = PlanJobs(c);
  ASSERT_EQ(plan.size(), static_cast<std::size_t>(kSelectJobs));
  EXPECT_EQ(plan[5].kind, JobKind::kSelect);
  EXPECT_EQ(plan[5].arm, "select/q");
  EXPECT_EQ(JobInputs(c, plan[5]),
            (std::vector<std::string>{"acting/q#0", "acting/q#1", "acting/q#2"}));
  EXPECT_EQ(JobInputs(c, plan[6]), (std::vector<std::string>{"acting/q#best"})) << "the teacher";
  const std::string path = dir.File("s.db");
  const RunSummary s = RunInto(c, path, 2);
  EXPECT_EQ(s.ran, kSelectJobs);
  EXPECT_EQ(s.failed, 0) << (s.errors.empty() ? "" : s.errors[0]);
  const ResultStore store = ResultStore::OpenReadOnly(path);
  std::vector<double> means;
  for (int i = 0; i < 3; ++i) means.push_back(store.Get("acting/q", i)->summary.at("mean"));
  const int argmax = static_cast<int>(std::max_element(means.begin(), means.end()) - means.begin());
  const TrialRecord selection = store.Get("select/q", 0).value();
  EXPECT_EQ(selection.summary.at("kind"), "selection");
  EXPECT_EQ(selection.summary.at("chosen"), argmax);
  EXPECT_EQ(selection.summary.at("mean").get<double>(), means[static_cast<std::size_t>(argmax)]);
  EXPECT_EQ(selection.summary.at("means").get<std::vector<double>>(), means);
  EXPECT_EQ(store.GetArtifact("acting/q#best"), store.GetArtifact(ActingArtifact("q", argmax)));
  const Policy chosen = ParsePolicy(*store.GetArtifact("acting/q#best"), "best");
  EXPECT_EQ(chosen.eval_games, 3);
  EXPECT_EQ(chosen.eval_mean, means[static_cast<std::size_t>(argmax)]);
  for (int t = 0; t < 3; ++t)
    EXPECT_EQ(store.Get("early", t)->summary.at("acting_instance"), argmax) << "trial " << t;
  EXPECT_FALSE(store.GetArtifact("acting/each#best").has_value()) << "select = each: no selection";
  EXPECT_FALSE(store.Has("select/each", 0));
  EXPECT_EQ(ParsePolicy(*store.GetArtifact("acting/each#0"), "each").eval_games, 0)
      << "select = each: the artifact is the plain policy, as before";
}

TEST(RunnerTest, SelectBestIsTheSameWithThreadsAndShards) {
  TempDir dir;
  const ExperimentConfig c = LoadText(dir, SelectText());
  RunInto(c, dir.File("one.db"), 1);
  RunInto(c, dir.File("two.db"), 2);
  const RunSummary s0 = RunInto(c, dir.File("s0.db"), 1, Shard{0, 2});
  const RunSummary s1 = RunInto(c, dir.File("s1.db"), 2, Shard{1, 2});
  EXPECT_EQ(s0.failed + s1.failed, 0);
  EXPECT_EQ(s1.planned, 7 + 4) << "every prerequisite, the selection included, and 4 trials";
  EXPECT_FALSE(ResultStore::OpenReadOnly(dir.File("s1.db")).Has("select/q", 0))
      << "shard 1 keeps the selection's artifact, shard 0 its record";
  const RunSummary again = RunInto(c, dir.File("s1.db"), 1, Shard{1, 2});
  EXPECT_EQ(again.ran, 0) << "its prerequisites count as done by their artifacts";
  MergeStores(dir.File("merged.db"), {dir.File("s0.db"), dir.File("s1.db")});
  const std::vector<TrialRecord> one = RecordsWithoutSeconds(dir.File("one.db"));
  ASSERT_EQ(one.size(), static_cast<std::size_t>(kSelectJobs));
  EXPECT_EQ(one, RecordsWithoutSeconds(dir.File("two.db")));
  EXPECT_EQ(one, RecordsWithoutSeconds(dir.File("merged.db")));
  EXPECT_EQ(Artifacts(dir.File("one.db")), Artifacts(dir.File("two.db")));
  EXPECT_EQ(Artifacts(dir.File("one.db")), Artifacts(dir.File("merged.db")));
}

TEST(RunnerTest, SelectBestResumesWithoutRetraining) {
  TempDir dir;
  const ExperimentConfig c = LoadText(dir, SelectText());
  const std::string full = dir.File("full.db");
  RunInto(c, full, 2);
  // as if a run had been stopped right after the instances: their records and artifacts only
  const std::string path = dir.File("s.db");
  {
    const ResultStore done = ResultStore::OpenReadOnly(full);
    Manifest m;
    m.config_text = c.resolved_text;
    m.config_hash = c.hash;
    ResultStore store = ResultStore::Open(path, m);
    for (const std::string group : {"q", "each"}) {
      for (int i = 0; i < c.FindActing(group)->count; ++i) {
        store.PutArtifact(ActingArtifact(group, i), *done.GetArtifact(ActingArtifact(group, i)));
        store.Put(*done.Get("acting/" + group, i));
      }
    }
  }
  const std::vector<TrialRecord> instances = ResultStore::OpenReadOnly(path).Load();
  const RunSummary s = RunInto(c, path, 1);
  EXPECT_EQ(s.skipped, 5) << "the five instances are not trained again";
  EXPECT_EQ(s.ran, kSelectJobs - 5);
  EXPECT_EQ(RecordsWithoutSeconds(path), RecordsWithoutSeconds(full));
  EXPECT_EQ(Artifacts(path), Artifacts(full));
  const ResultStore after = ResultStore::OpenReadOnly(path);
  for (const TrialRecord& r : instances)
    EXPECT_EQ(after.Get(r.arm, r.trial)->seconds, r.seconds) << "the stored instance is kept";
  const RunSummary again = RunInto(c, path, 2);
  EXPECT_EQ(again.ran, 0);
  EXPECT_EQ(again.skipped, kSelectJobs) << "the selection too is done";
}

}  // namespace
}  // namespace ltt
