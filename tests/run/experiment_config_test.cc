// Loading experiment files: every refusal is one exact "file:line: key: what" message, and
// scales and overrides change the resolved config (and so its hash) and nothing else.
#include "ltt/run/experiment_config.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "run_test_util.h"

namespace ltt {
namespace {

using testing::ErrorOf;
using testing::LoadText;
using testing::ShippedPolicyPath;
using testing::TempDir;
using testing::WriteFile;

class ConfigErrorTest : public ::testing::Test {
 protected:
  // The error loading `text` gives, with the file's path written as FILE so the expected
  // messages stay readable.
  std::string ErrorFor(const std::string& text, const std::string& scale = "",
                       const std::vector<std::string>& overrides = {}) {
    const std::string path = WriteFile(dir_, "e.toml", text);
    std::string message = ErrorOf([&] { LoadExperiment(path, scale, overrides); });
    for (auto at = message.find(path); at != std::string::npos; at = message.find(path))
      message.replace(at, path.size(), "FILE");
    return message;
  }

  TempDir dir_;
};

// A policy file's line in an experiment; the path is absolute, so the file can live anywhere.
std::string FileLine() { return "file = \"" + ShippedPolicyPath() + "\"\n"; }

TEST_F(ConfigErrorTest, UnknownKeyNamesTheKeysThatExist) {
  EXPECT_EQ(
      ErrorFor("[experiment]\n"
               "name = \"x\"\n"
               "[protocol]\n"
               "episodes = 3\n"
               "episods = 4\n"
               "[[arm]]\n"
               "name = \"a\"\n"),
      "FILE:5: protocol.episods: unknown key (expected one of episodes, eval_every, eval_games)");
  EXPECT_EQ(ErrorFor("[experiment]\n"
                     "name = \"x\"\n"
                     "[[arm]]\n"
                     "name = \"a\"\n"
                     "teachr = \"early\"\n"),
            "FILE:5: arm[0].teachr: unknown key (expected one of acting, acting_per_trial, budget, "
            "intention, "
            "learned, name, panel, student, teacher, update_acting)");
}

TEST_F(ConfigErrorTest, WrongTypesSayWhatWasExpected) {
  EXPECT_EQ(ErrorFor("[experiment]\nname = \"x\"\ntrials = \"three\"\n[[arm]]\nname = \"a\"\n"),
            "FILE:3: experiment.trials: expected a whole number");
  EXPECT_EQ(ErrorFor("[experiment]\nname = 5\n[[arm]]\nname = \"a\"\n"),
            "FILE:2: experiment.name: expected a string");
  EXPECT_EQ(ErrorFor("[experiment]\nname = \"x\"\n[[arm]]\nname = \"a\"\nupdate_acting = 1\n"),
            "FILE:5: arm[0].update_acting: expected true or false");
  EXPECT_EQ(ErrorFor("[experiment]\nname = \"x\"\n[[acting]]\nname = \"p\"\nalpha = \"big\"\n"),
            "FILE:5: acting[0].alpha: expected a number");
  EXPECT_EQ(ErrorFor("arm = 3\n[experiment]\nname = \"x\"\n"),
            "FILE:1: arm: expected [[arm]] tables");
}

TEST_F(ConfigErrorTest, OutOfRangeValuesGiveTheRange) {
  EXPECT_EQ(
      ErrorFor("[experiment]\nname = \"x\"\n[protocol]\nepisodes = 0\n[[arm]]\nname = \"a\"\n"),
      "FILE:4: protocol.episodes: 0: expected 1..100000000");
  EXPECT_EQ(ErrorFor("[experiment]\nname = \"x\"\n[[acting]]\nname = \"p\"\nepsilon = 1.5\n"),
            "FILE:5: acting[0].epsilon: 1.5: expected a number in 0..1");
  EXPECT_EQ(ErrorFor("[experiment]\nname = \"x\"\nseed = -1\n[[arm]]\nname = \"a\"\n"),
            "FILE:3: experiment.seed: expected a whole number >= 0");
  EXPECT_EQ(ErrorFor("[experiment]\nname = \"x\"\nrules = \"arcade\"\n[[arm]]\nname = \"a\"\n"),
            "FILE:3: experiment.rules: 'arcade': expected one of human-study, paper");
}

TEST_F(ConfigErrorTest, UnknownSection) {
  EXPECT_EQ(
      ErrorFor("[experiment]\nname = \"x\"\n[protcol]\nepisodes = 3\n[[arm]]\nname = \"a\"\n"),
      "FILE:3: protcol: unknown section (expected experiment, protocol, acting, teacher, arm, "
      "matrix, teacher_matrix, scale)");
}

TEST_F(ConfigErrorTest, ExperimentAndItsNameAreRequired) {
  EXPECT_EQ(ErrorFor("[experiment]\nseed = 3\n[[arm]]\nname = \"a\"\n"),
            "FILE:1: experiment.name: missing (required)");
  EXPECT_EQ(ErrorFor("[[arm]]\nname = \"a\"\n"), "FILE: [experiment]: missing (required)");
  EXPECT_EQ(ErrorFor("[experiment]\nname = \"x\"\n"),
            "FILE: nothing to run: add [[arm]], [[matrix]], [[acting]] or [[teacher]] tables");
}

TEST_F(ConfigErrorTest, DuplicateNamesWithinAKind) {
  EXPECT_EQ(ErrorFor("[experiment]\nname = \"x\"\n[[arm]]\nname = \"a\"\n[[arm]]\nname = \"a\"\n"),
            "FILE:6: arm[1].name: 'a' is used twice");
  // kinds are separate name spaces: an arm may share its [[acting]]'s name
  EXPECT_EQ(ErrorFor("[experiment]\nname = \"x\"\n[[acting]]\nname = \"a\"\n" + FileLine() +
                     "[[arm]]\nname = \"a\"\nteacher = \"early\"\nacting = \"a\"\n"),
            "(no ltt::Error thrown)");
}

TEST_F(ConfigErrorTest, ArmNamesMayNotLookLikePrerequisiteJobs) {
  // the store keys an [[acting]]'s records as acting/NAME: an arm of that name would collide
  EXPECT_EQ(ErrorFor("[experiment]\nname = \"x\"\n[[arm]]\nname = \"acting/p\"\n"),
            "FILE:4: arm[0].name: 'acting/p': arm names may not start with acting/, select/ or "
            "teacher/");
  EXPECT_EQ(ErrorFor("[experiment]\nname = \"x\"\n[[arm]]\nname = \"teacher/t\"\n"),
            "FILE:4: arm[0].name: 'teacher/t': arm names may not start with acting/, select/ or "
            "teacher/");
  EXPECT_EQ(ErrorFor("[experiment]\nname = \"x\"\n[[arm]]\nname = \"select/q\"\n"),
            "FILE:4: arm[0].name: 'select/q': arm names may not start with acting/, select/ or "
            "teacher/");
}

// Names become parts of store keys, job names and report paths: empty or path-like names are
// refused in every kind, names with '/' separators ("low/early") are kept.
TEST_F(ConfigErrorTest, EmptyAndPathLikeNamesAreRefused) {
  const std::string arm = "[experiment]\nname = \"x\"\n[[arm]]\nname = ";
  EXPECT_EQ(ErrorFor(arm + "\"\"\n"), "FILE:4: arm[0].name: '': a name may not be empty");
  EXPECT_EQ(ErrorFor(arm + "\"../a\"\n"),
            "FILE:4: arm[0].name: '../a': a name may not have a part '..'");
  EXPECT_EQ(ErrorFor(arm + "\"low/./a\"\n"),
            "FILE:4: arm[0].name: 'low/./a': a name may not have a part '.'");
  EXPECT_EQ(ErrorFor(arm + "\"/a\"\n"), "FILE:4: arm[0].name: '/a': a name may not start with '/'");
  EXPECT_EQ(ErrorFor(arm + "\"a//b\"\n"),
            "FILE:4: arm[0].name: 'a//b': a name may not have an empty part");
  EXPECT_EQ(ErrorFor(arm + "\"a/\"\n"),
            "FILE:4: arm[0].name: 'a/': a name may not have an empty part");
  EXPECT_EQ(ErrorFor(arm + "\"a\\nb\"\n"),
            "FILE:4: arm[0].name: a name may not hold control characters");
  EXPECT_EQ(ErrorFor("[experiment]\nname = \"\"\n[[arm]]\nname = \"a\"\n"),
            "FILE:2: experiment.name: '': a name may not be empty");
  EXPECT_EQ(ErrorFor("[experiment]\nname = \"x\"\n[[acting]]\nname = \"\"\n"),
            "FILE:4: acting[0].name: '': a name may not be empty");
  EXPECT_EQ(ErrorFor("[experiment]\nname = \"x\"\n[[acting]]\nname = \"q\"\n[[teacher]]\nname = "
                     "\"t/..\"\nacting = \"q\"\n"),
            "FILE:6: teacher[0].name: 't/..': a name may not have a part '..'");
  // separators are fine, and so are dots inside a part
  EXPECT_EQ(ErrorFor(arm + "\"low/early/q-gamma-0.9\"\n"), "(no ltt::Error thrown)");
  EXPECT_EQ(ErrorFor("[experiment]\nname = \"x\"\n[[acting]]\nname = \"q\"\nepisodes = 2\n"
                     "[[teacher]]\nname = \"off/known\"\nacting = \"q\"\n"),
            "(no ltt::Error thrown)");
}

TEST_F(ConfigErrorTest, SelectIsEachOrBestAndBestIsOnePolicyForEveryTrial) {
  EXPECT_EQ(ErrorFor("[experiment]\nname = \"x\"\n[[acting]]\nname = \"q\"\nselect = \"top\"\n"),
            "FILE:5: acting[0].select: 'top': expected one of best, each");
  EXPECT_EQ(ErrorFor("[experiment]\nname = \"x\"\n[[acting]]\nname = \"q\"\ncount = 3\n"
                     "select = \"best\"\n[[arm]]\nname = \"every\"\nteacher = \"every\"\n"
                     "acting = \"q\"\nacting_per_trial = true\n"),
            "FILE:11: arm[0].acting_per_trial: true: [[acting]] 'q' has select = \"best\", one "
            "policy for every trial (set acting_per_trial = false, or select = \"each\" there)");
  EXPECT_EQ(ErrorFor("[experiment]\nname = \"x\"\n[[acting]]\nname = \"q\"\ncount = 3\n"
                     "select = \"best\"\n[[arm]]\nname = \"every\"\nteacher = \"every\"\n"
                     "acting = \"q\"\n"),
            "(no ltt::Error thrown)");
}

TEST_F(ConfigErrorTest, AdvisingTeacherNeedsAnActingPolicy) {
  EXPECT_EQ(ErrorFor("[experiment]\nname = \"x\"\n[[arm]]\nname = \"a\"\nteacher = \"early\"\n"),
            "FILE:5: arm[0].acting: missing: teacher 'early' needs an acting policy");
}

TEST_F(ConfigErrorTest, UnknownActingOrTeacherNames) {
  EXPECT_EQ(ErrorFor("[experiment]\nname = \"x\"\n[[arm]]\nname = \"a\"\nteacher = \"early\"\n"
                     "acting = \"nosuch\"\n"),
            "FILE:6: arm[0].acting: 'nosuch': no [[acting]] with that name");
  // even where the teacher gives no advice: the run would otherwise fail at the trial
  EXPECT_EQ(ErrorFor("[experiment]\nname = \"x\"\n[[arm]]\nname = \"a\"\nacting = \"nosuch\"\n"),
            "FILE:5: arm[0].acting: 'nosuch': no [[acting]] with that name");
  EXPECT_EQ(
      ErrorFor("[experiment]\nname = \"x\"\n[[teacher]]\nname = \"t\"\nacting = \"nosuch\"\n"),
      "FILE:5: teacher[0].acting: 'nosuch': no [[acting]] with that name");
  const std::string acting = "[experiment]\nname = \"x\"\n[[acting]]\nname = \"p\"\n" + FileLine();
  EXPECT_EQ(ErrorFor(acting + "[[arm]]\nname = \"a\"\nteacher = \"qteach-off\"\nacting = \"p\"\n"
                              "learned = \"nosuch\"\n"),
            "FILE:10: arm[0].learned: 'nosuch': teacher 'qteach-off' needs learned = the name of a "
            "[[teacher]]");
  EXPECT_EQ(
      ErrorFor(acting + "[[arm]]\nname = \"a\"\nteacher = \"qteach-off\"\nacting = \"p\"\n"),
      "FILE:6: arm[0].learned: '': teacher 'qteach-off' needs learned = the name of a [[teacher]]");
  EXPECT_EQ(
      ErrorFor(
          acting +
          "[[arm]]\nname = \"a\"\nteacher = \"early\"\nacting = \"p\"\nlearned = \"nosuch\"\n"),
      "FILE:10: arm[0].learned: 'nosuch': no [[teacher]] with that name");
}

TEST_F(ConfigErrorTest, LearnedTeacherKindMustMatchTheArmsTeacher) {
  EXPECT_EQ(
      ErrorFor(
          "[experiment]\nname = \"x\"\n[[acting]]\nname = \"p\"\n" + FileLine() +
          "[[teacher]]\nname = \"t\"\nkind = \"qteach-off\"\nacting = \"p\"\n"
          "[[arm]]\nname = \"a\"\nteacher = \"zimmer\"\nintention = \"known\"\nacting = \"p\"\n"
          "learned = \"t\"\n"),
      "FILE:15: arm[0].learned: 't' is a qteach-off teacher, the arm's teacher is zimmer");
}

TEST_F(ConfigErrorTest, IntentionRequiringTeachersNeedKnownIntention) {
  const std::string acting = "[experiment]\nname = \"x\"\n[[acting]]\nname = \"p\"\n" + FileLine();
  EXPECT_EQ(
      ErrorFor(acting + "[[arm]]\nname = \"a\"\nteacher = \"mistake:t=100\"\nacting = \"p\"\n"),
      "FILE:8: arm[0].intention: teacher 'mistake:t=100' needs the student's intended action: "
      "set intention = \"known\"");
  EXPECT_EQ(ErrorFor(acting + "[[arm]]\nname = \"a\"\nteacher = \"predictive\"\nacting = \"p\"\n"
                              "intention = \"unknown\"\n"),
            "FILE:8: arm[0].intention: teacher 'predictive' needs the student's intended action: "
            "set intention = \"known\"");
  EXPECT_EQ(
      ErrorFor(acting + "[[teacher]]\nname = \"t\"\nkind = \"qteach-on\"\nacting = \"p\"\n"),
      "FILE:6: teacher[0].intention: qteach-on needs the student's intended action: use \"known\"");
}

TEST_F(ConfigErrorTest, BadSpecsAndPolicyFiles) {
  EXPECT_EQ(
      ErrorFor("[experiment]\nname = \"x\"\n[[acting]]\nname = \"p\"\nfile = \"missing.policy\"\n"),
      "FILE:5: acting[0].file: 'missing.policy': cannot open the policy file");
  const std::string student =
      ErrorFor("[experiment]\nname = \"x\"\n[[arm]]\nname = \"a\"\nstudent = \"sarsa\"\n");
  EXPECT_EQ(student.rfind("FILE:5: arm[0].student: ", 0), 0u) << student;
  const std::string teacher =
      ErrorFor("[experiment]\nname = \"x\"\n[[arm]]\nname = \"a\"\nteacher = \"wizard\"\n");
  EXPECT_EQ(teacher.rfind("FILE:5: arm[0].teacher: ", 0), 0u) << teacher;
}

TEST_F(ConfigErrorTest, AnActingFileOfAnotherDomainIsRefusedWhenLoaded) {
  // before this check, such a file passed `run --dry-run` and then stored failed jobs
  WriteFile(dir_, "gw.policy",
            "ltt-policy 1\ndomain gridworld\nfeatures table\nbias 0\nweights 1\n0\nend\n");
  EXPECT_EQ(
      ErrorFor("[experiment]\nname = \"x\"\n[[acting]]\nname = \"p\"\nfile = \"gw.policy\"\n"),
      "FILE:5: acting[0].file: gw.policy: a policy for gridworld (view table), used on "
      "pacman: expected a pacman policy");
  const std::string pacman_on_gridworld =
      ErrorFor("[experiment]\nname = \"x\"\ndomain = \"gridworld\"\n[[acting]]\nname = \"p\"\n" +
               FileLine());
  EXPECT_NE(pacman_on_gridworld.find("a policy for pacman (view custom), used on gridworld"),
            std::string::npos)
      << pacman_on_gridworld;
}

TEST_F(ConfigErrorTest, UndefinedScale) {
  const std::string base = "[experiment]\nname = \"x\"\n[[arm]]\nname = \"a\"\n";
  EXPECT_EQ(ErrorFor(base + "[scale.tiny]\n\"experiment.trials\" = 2\n", "huge"),
            "FILE: scale 'huge' is not defined (defined: tiny)");
  EXPECT_EQ(ErrorFor(base, "huge"), "FILE: scale 'huge' is not defined (defined: none)");
}

TEST_F(ConfigErrorTest, BadOverrides) {
  const std::string base = "[experiment]\nname = \"x\"\n[[arm]]\nname = \"a\"\n";
  // an override has no line of its own
  EXPECT_EQ(ErrorFor(base, "", {"experiment.trials=abc"}),
            "FILE:(override): experiment.trials: expected a whole number");
  EXPECT_EQ(ErrorFor(base, "", {"experiment.trails=3"}),
            "FILE:(override): experiment.trails: unknown key (expected one of domain, name, rules, "
            "seed, trials)");
  EXPECT_EQ(ErrorFor(base, "", {"nosuch.key=1"}),
            "override 'nosuch.key=1': 'nosuch.key': no section 'nosuch' in the experiment");
  EXPECT_EQ(ErrorFor(base, "", {"trials=3"}),
            "override 'trials=3': 'trials': expected section.key (e.g. experiment.trials)");
  EXPECT_EQ(ErrorFor(base, "", {"experiment.trials"}),
            "override 'experiment.trials': expected key=value");
  EXPECT_EQ(ErrorFor(base, "", {"arm.b.budget=3"}),
            "override 'arm.b.budget=3': 'arm.b.budget': no arm named 'b'");
  EXPECT_EQ(ErrorFor(base, "", {"experiment.trials=[1, 2]"}),
            "override 'experiment.trials=[1, 2]': 'experiment.trials': expected a number, "
            "true/false or a string");
  // a scale's keys must be quoted: unquoted, TOML reads them as nested tables
  EXPECT_EQ(ErrorFor(base + "[scale.s]\narm.budget = 3\n", "s"),
            "FILE:6: 'arm': expected section.key (e.g. experiment.trials)");
  EXPECT_EQ(ErrorFor(base + "[scale.s]\n\"arm.budget\" = -1\n", "s"),
            "FILE:(override): arm[0].budget: -1: expected 0..100000000");
}

// toml++ recursed once per part of a dotted key or table header: 50,000 parts overflowed the
// stack. They are refused, naming the line, before toml++ sees the text.
TEST_F(ConfigErrorTest, DeepKeysAreRefusedNamingTheLine) {
  std::string deep = "a";
  for (int i = 1; i < 50000; ++i) deep += ".a";
  const std::string head = "[experiment]\nname = \"x\"\n";
  const std::string message =
      "a key with more than 64 parts (a dotted key or [table] header; "
      "ltt's keys have at most 3)";
  EXPECT_EQ(ErrorFor(head + deep + " = 1\n[[arm]]\nname = \"a\"\n"), "FILE:3: " + message);
  EXPECT_EQ(ErrorFor(head + "# a comment\n[" + deep + "]\n"), "FILE:4: " + message);
  EXPECT_EQ(ErrorFor(head + "[[" + deep + "]]\n"), "FILE:3: " + message);
  // in a value given on the command line too
  const std::string base = head + "[[arm]]\nname = \"a\"\n";
  EXPECT_NE(ErrorFor(base, "", {"experiment.trials=1\n" + deep + "=2"}).find(message),
            std::string::npos);
  // dots inside strings and comments are no key's
  EXPECT_EQ(ErrorFor(head + "seed = 1 # " + deep + "\n[[arm]]\nname = \"" + deep + "\"\n"),
            "(no ltt::Error thrown)");
}

TEST_F(ConfigErrorTest, OnlyARegularFileOfAtMost16MiBIsRead) {
  EXPECT_EQ(ErrorOf([] { LoadExperiment("/dev/zero"); }),
            "/dev/zero: not an experiment file: not a regular file (a device, FIFO or socket)");
  EXPECT_EQ(ErrorOf([&] { LoadExperiment(dir_.path().string()); }),
            dir_.path().string() + ": not an experiment file: it is a directory");
  EXPECT_EQ(ErrorFor(std::string((16 << 20) + 1, '#')),
            "FILE: the experiment file is larger than 16 MiB (is it the right file?)");
}

// 100,000 trials of 300 arms planned 30 million jobs: bad_alloc, an internal error.
TEST_F(ConfigErrorTest, AnExperimentOfTooManyJobsIsRefusedNamingTheLimit) {
  std::string text = "[experiment]\nname = \"x\"\ntrials = 100000\n";
  for (int a = 0; a < 300; ++a) text += "[[arm]]\nname = \"a" + std::to_string(a) + "\"\n";
  EXPECT_EQ(
      ErrorFor(text),
      "FILE: 30000000 jobs (experiment.trials 100000 x 300 [[arm]] tables, and the [[acting]] "
      "and [[teacher]] jobs): expected at most 1000000; split the experiment or use fewer "
      "trials");
  EXPECT_EQ(ErrorFor("[experiment]\nname = \"x\"\ntrials = 10\n[[arm]]\nname = \"a\"\n", "",
                     {"experiment.trials=100000"}),
            "(no ltt::Error thrown)");
}

TEST_F(ConfigErrorTest, AScaleCannotBeOverridden) {
  const std::string base =
      "[experiment]\nname = \"x\"\n[[arm]]\nname = \"a\"\n"
      "[scale.tiny]\n\"experiment.trials\" = 2\n";
  EXPECT_EQ(ErrorFor(base, "", {"scale.tiny.experiment.trials=1"}),
            "override 'scale.tiny.experiment.trials=1': 'scale.tiny.experiment.trials': scales "
            "cannot be overridden (choose one with --scale NAME and override the keys "
            "themselves, e.g. experiment.trials=3)");
}

TEST_F(ConfigErrorTest, LongValuesAreShortenedInErrors) {
  const std::string base = "[experiment]\nname = \"x\"\n[[arm]]\nname = \"a\"\n";
  const std::string digits(300, '9');
  EXPECT_EQ(ErrorFor(base, "", {"nosuch." + digits + "=1"}),
            "override 'nosuch." + std::string(33, '9') + "…': 'nosuch." + std::string(33, '9') +
                "…': no section 'nosuch' in the experiment");
}

// A small experiment with a scale, two arms and two acting policies, to resolve.
std::string Resolvable() {
  return "[experiment]\n"
         "name = \"res\"\n"
         "trials = 30\n"
         "[protocol]\n"
         "episodes = 1000\n"
         "[[acting]]\n"
         "name = \"q\"\n"
         "[[acting]]\n"
         "name = \"q-gamma-0.9\"\n"
         "gamma = 0.9\n"
         "[[arm]]\n"
         "name = \"none\"\n"
         "[[arm]]\n"
         "name = \"every.4\"\n"
         "teacher = \"every:n=4\"\n"
         "acting = \"q\"\n"
         "[scale.tiny]\n"
         "\"experiment.trials\" = 2\n"
         "\"protocol.episodes\" = 3\n"
         "\"acting.episodes\" = 5\n"
         "\"acting.q-gamma-0.9.episodes\" = 7\n"  // named: wins over acting.episodes
         "\"arm.every.4.budget\" = 9\n"
         "\"arm.budget\" = 50\n";
}

TEST(ConfigResolveTest, DefaultsApplyWhereTheFileIsSilent) {
  TempDir dir;
  const ExperimentConfig c = LoadText(dir, "[experiment]\nname = \"d\"\n[[arm]]\nname = \"a\"\n");
  EXPECT_EQ(c.seed, 1u);
  EXPECT_EQ(c.trials, 30);
  EXPECT_EQ(c.rules, "paper");
  EXPECT_EQ(c.episodes, 1000);
  EXPECT_EQ(c.eval_every, 10);
  EXPECT_EQ(c.eval_games, 30);
  ASSERT_EQ(c.arms.size(), 1u);
  EXPECT_EQ(c.arms[0].trial.student.text, "sarsa:depth");
  EXPECT_EQ(c.arms[0].trial.teacher, "none");
  EXPECT_EQ(c.arms[0].trial.budget, 1000);
  EXPECT_EQ(c.arms[0].panel, "default");
  EXPECT_EQ(c.scale, "");
}

TEST(ConfigResolveTest, ScaleChangesValuesAndNamedKeysWin) {
  TempDir dir;
  const ExperimentConfig full = LoadText(dir, Resolvable());
  const ExperimentConfig tiny = LoadText(dir, Resolvable(), "tiny");
  EXPECT_EQ(full.trials, 30);
  EXPECT_EQ(full.episodes, 1000);
  EXPECT_EQ(full.acting[0].episodes, 1000);
  EXPECT_EQ(tiny.scale, "tiny");
  EXPECT_EQ(tiny.trials, 2);
  EXPECT_EQ(tiny.episodes, 3);
  EXPECT_EQ(tiny.acting[0].episodes, 5);
  EXPECT_EQ(tiny.acting[1].episodes, 7)
      << "section.NAME.key must beat section.key, whatever the order";
  EXPECT_EQ(tiny.arms[0].trial.budget, 50);
  EXPECT_EQ(tiny.arms[1].trial.budget, 9) << "names may contain dots";
  EXPECT_NE(full.hash, tiny.hash);
  EXPECT_NE(full.resolved_text, tiny.resolved_text);
  EXPECT_NE(tiny.resolved_text.find("scale = 'tiny'"), std::string::npos) << tiny.resolved_text;
  EXPECT_EQ(tiny.resolved_text.find("[scale"), std::string::npos)
      << "the scales themselves are not part of it";
}

TEST(ConfigResolveTest, OverridesApplyAfterTheScaleInOrder) {
  TempDir dir;
  const ExperimentConfig c =
      LoadText(dir, Resolvable(), "tiny",
               {"experiment.trials=4", "arm.budget=11", "arm.none.budget=12",
                "experiment.rules=human-study", "acting.q.gamma=0.5", "experiment.seed=77"});
  EXPECT_EQ(c.trials, 4);
  EXPECT_EQ(c.arms[0].trial.budget, 12);
  EXPECT_EQ(c.arms[1].trial.budget, 11) << "the command line comes after the scale";
  EXPECT_EQ(c.rules, "human-study") << "a bare word is a string";
  EXPECT_DOUBLE_EQ(c.acting[0].params.gamma, 0.5);
  EXPECT_DOUBLE_EQ(c.acting[1].params.gamma, 0.9);
  EXPECT_EQ(c.seed, 77u);
  EXPECT_EQ(c.episodes, 3);
  const ExperimentConfig later =
      LoadText(dir, Resolvable(), "tiny", {"arm.none.budget=12", "arm.budget=11"});
  EXPECT_EQ(later.arms[0].trial.budget, 11) << "command-line overrides apply in the order given";
}

TEST(ConfigResolveTest, OverridingAnAbsentOptionalSectionCreatesIt) {
  TempDir dir;
  const ExperimentConfig c = LoadText(dir, "[experiment]\nname = \"d\"\n[[arm]]\nname = \"a\"\n",
                                      "", {"protocol.episodes=7"});
  EXPECT_EQ(c.episodes, 7);
  EXPECT_EQ(c.eval_games, 30);
}

TEST(ConfigResolveTest, HashFollowsTheResolvedValuesOnly) {
  TempDir dir;
  const std::string path = WriteFile(dir, "a.toml", Resolvable());
  const ExperimentConfig a = LoadExperiment(path);
  const ExperimentConfig b = LoadExperiment(path);
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_EQ(a.resolved_text, b.resolved_text);
  EXPECT_EQ(a.hash, HexDigest(a.resolved_text));
  EXPECT_EQ(a.hash.size(), 16u);
  // comments and layout are not part of the config; values are
  const ExperimentConfig commented = LoadText(dir, "# a comment\n\n" + Resolvable());
  EXPECT_EQ(commented.hash, a.hash);
  EXPECT_EQ(LoadExperiment(path, "", {"experiment.trials=30"}).hash, a.hash)
      << "an override equal to the file";
  const ExperimentConfig changed = LoadExperiment(path, "", {"experiment.trials=31"});
  EXPECT_NE(changed.hash, a.hash);
  EXPECT_NE(changed.resolved_text.find("trials = 31"), std::string::npos);
  EXPECT_NE(LoadExperiment(path, "", {"arm.every.4.budget=999"}).hash, a.hash);
  EXPECT_EQ(LoadExperiment(path, "tiny").hash, LoadExperiment(path, "tiny").hash);
}

TEST(ConfigResolveTest, PolicyFilesResolveBesideTheExperimentAndEnterTheHashByContent) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "policies");
  const std::string policy = testing::ReadBytes(ShippedPolicyPath());
  WriteFile(dir, "policies/p.policy", policy);
  const std::string text =
      "[experiment]\nname = \"x\"\n[[acting]]\nname = \"p\"\nfile = \"policies/p.policy\"\n"
      "count = 4\n";
  const ExperimentConfig c = LoadText(dir, text);
  ASSERT_EQ(c.acting.size(), 1u);
  EXPECT_EQ(c.acting[0].file_text, policy);
  EXPECT_EQ(c.acting[0].count, 1) << "a given policy is one instance";
  EXPECT_NE(c.resolved_text.find("file_digest = '" + HexDigest(policy) + "'"), std::string::npos)
      << c.resolved_text;
  WriteFile(dir, "policies/p.policy", policy + "# edited\n");
  EXPECT_NE(LoadText(dir, text).hash, c.hash) << "another policy is another experiment";
}

}  // namespace
}  // namespace ltt

namespace ltt {
namespace {

// A [[teacher]] block starts from its kind's training defaults; Zimmer's tiled form explores
// at its own constant rate unless the block gives epsilon, and its linear forms decay from 0.5.
TEST(ConfigResolveTest, TeacherBlocksStartFromTheirKindsTrainingDefaults) {
  TempDir dir;
  const std::string head = "[experiment]\nname = \"z\"\n[[acting]]\nname = \"p\"\n";
  const auto block = [](const std::string& name, const std::string& extra) {
    return "[[teacher]]\nname = \"" + name + "\"\nkind = \"zimmer\"\nintention = \"known\"\n" +
           "acting = \"p\"\n" + extra;
  };
  const ExperimentConfig c =
      LoadText(dir, head + block("tiled", "") + block("tiled-eps", "epsilon = 0.2\n") +
                        block("linear", "value_form = \"separate\"\n") +
                        "[[teacher]]\nname = \"q\"\nacting = \"p\"\n");
  ASSERT_EQ(c.teachers.size(), 4u);
  EXPECT_EQ(TeachingValueFormName(c.teachers[0].training.options.value_form), "tiled");
  EXPECT_EQ(c.teachers[0].training.epsilon_start, 0.0001);
  EXPECT_EQ(c.teachers[0].training.options.params.lambda, 0.999);
  EXPECT_EQ(c.teachers[0].training.options.params.alpha, 0.02);
  EXPECT_TRUE(c.teachers[0].training.options.keep_best);
  EXPECT_EQ(c.teachers[0].training.options.tilings, 8);
  EXPECT_EQ(c.teachers[1].training.epsilon_start, 0.2);
  EXPECT_EQ(TeachingValueFormName(c.teachers[2].training.options.value_form), "separate");
  EXPECT_EQ(c.teachers[2].training.epsilon_start, 0.5);
  EXPECT_EQ(TeachingValueFormName(c.teachers[3].training.options.value_form), "afterstate");
  EXPECT_EQ(c.teachers[3].training.options.budget_tiles, 16);
  EXPECT_FALSE(c.teachers[3].training.options.keep_best);
}

}  // namespace
}  // namespace ltt
