// [[matrix]] blocks: a block is the hand-written [[arm]] tables it abbreviates, in a fixed
// order, so the resolved config (and with it the config hash, the plan and the store) is the
// same; a malformed block is one "file:line: matrix[i].key: what" error.
#include "ltt/run/arm_matrix.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "ltt/run/experiment_config.h"
#include "ltt/run/plan.h"
#include "run_test_util.h"

namespace ltt {
namespace {

using testing::ErrorOf;
using testing::LoadText;
using testing::TempDir;
using testing::WriteFile;

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> ArmNames(const ExperimentConfig& c) {
  std::vector<std::string> names;
  for (const ArmBlock& a : c.arms) names.push_back(a.name);
  return names;
}

// Every field of every block and every job of the plan.
void ExpectSamePlans(const ExperimentConfig& a, const ExperimentConfig& b) {
  EXPECT_EQ(a.resolved_text, b.resolved_text);
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.trials, b.trials);
  ASSERT_EQ(a.arms.size(), b.arms.size());
  for (std::size_t i = 0; i < a.arms.size(); ++i) {
    const ArmBlock &x = a.arms[i], &y = b.arms[i];
    SCOPED_TRACE("arm " + x.name);
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.panel, y.panel);
    EXPECT_EQ(x.trial.student.text, y.trial.student.text);
    EXPECT_EQ(x.trial.teacher, y.trial.teacher);
    EXPECT_EQ(x.learned, y.learned);
    EXPECT_EQ(x.acting, y.acting);
    EXPECT_EQ(x.acting_per_trial, y.acting_per_trial);
    EXPECT_EQ(x.trial.budget, y.trial.budget);
    EXPECT_EQ(x.trial.intention, y.trial.intention);
    EXPECT_EQ(x.trial.update_acting, y.trial.update_acting);
  }
  ASSERT_EQ(a.acting.size(), b.acting.size());
  for (std::size_t i = 0; i < a.acting.size(); ++i) {
    EXPECT_EQ(a.acting[i].name, b.acting[i].name);
    EXPECT_EQ(a.acting[i].file_text, b.acting[i].file_text);
  }
  ASSERT_EQ(a.teachers.size(), b.teachers.size());
  for (std::size_t i = 0; i < a.teachers.size(); ++i)
    EXPECT_EQ(a.teachers[i].name, b.teachers[i].name);
  const std::vector<Job> pa = PlanJobs(a), pb = PlanJobs(b);
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) {
    EXPECT_EQ(pa[i].kind, pb[i].kind);
    EXPECT_EQ(pa[i].arm, pb[i].arm);
    EXPECT_EQ(pa[i].trial, pb[i].trial);
    EXPECT_EQ(pa[i].seed, pb[i].seed);
    EXPECT_EQ(pa[i].block, pb[i].block);
  }
}

// The shipped experiments written with [[matrix]] against the hand-written files they
// replaced (kept in tests/data/hand-written): the reference is loaded from a folder beside a
// link to data/, so its relative policy paths, and so its resolved text, are the shipped
// file's.
TEST(ArmMatrixTest, ShippedExperimentsExpandToTheirHandWrittenFiles) {
  const std::filesystem::path source(LTT_SOURCE_DIR);
  TempDir dir;
  const std::filesystem::path root(dir.path());
  std::filesystem::create_directory_symlink(source / "data", root / "data");
  std::filesystem::create_directory(root / "experiments");
  for (const std::string name :
       {"advice-distribution", "advice-quality", "threshold-sensitivity"}) {
    const std::string shipped = (source / "experiments" / (name + ".toml")).string();
    ASSERT_NE(Read(shipped).find("[[matrix]]"), std::string::npos) << shipped;
    const std::string reference = (root / "experiments" / (name + ".toml")).string();
    std::filesystem::copy_file(source / "tests/data/hand-written" / (name + ".toml"), reference);
    ASSERT_EQ(Read(reference).find("[[matrix]]"), std::string::npos) << reference;
    for (const std::string scale : {"", "quick", "tiny"}) {
      SCOPED_TRACE(name + " at scale '" + scale + "'");
      ExpectSamePlans(LoadExperiment(reference, scale), LoadExperiment(shipped, scale));
    }
  }
}

const char* kHeader = "[experiment]\nname = \"x\"\n[[acting]]\nname = \"p\"\nepisodes = 1\n";

TEST(ArmMatrixTest, TheFirstListVariesSlowestAndPatternsFillTheName) {
  TempDir dir;
  const ExperimentConfig c = LoadText(dir, std::string(kHeader) +
                                               "[[matrix]]\n"
                                               "name = \"{student}-{teacher}-b{budget}\"\n"
                                               "student = [\"sarsa:depth\", \"q:depth\"]\n"
                                               "teacher = [\"early\", \"importance:t=20\"]\n"
                                               "acting = \"p\"\n"
                                               "budget = [10, 20]\n");
  EXPECT_EQ(ArmNames(c),
            (std::vector<std::string>{
                "sarsa:depth-early-b10", "sarsa:depth-early-b20", "sarsa:depth-importance:t=20-b10",
                "sarsa:depth-importance:t=20-b20", "q:depth-early-b10", "q:depth-early-b20",
                "q:depth-importance:t=20-b10", "q:depth-importance:t=20-b20"}));
  EXPECT_EQ(c.arms[3].trial.student.text, "sarsa:depth");
  EXPECT_EQ(c.arms[3].trial.teacher, "importance:t=20");
  EXPECT_EQ(c.arms[3].trial.budget, 20);
  EXPECT_EQ(c.arms[3].acting, "p");
}

TEST(ArmMatrixTest, AlternativesVariablesAndExcludes) {
  TempDir dir;
  const ExperimentConfig c = LoadText(
      dir, std::string(kHeader) +
               "[[matrix]]\n"
               "name = \"{panel}/{method}\"\n"
               "students = [\n"
               "  { panel = \"low\", student = \"sarsa:depth\", t = 100 },\n"
               "  { panel = \"high\", student = \"sarsa:custom\", t = 200 },\n"
               "]\n"
               "methods = [\n"
               "  { method = \"none\" },\n"
               "  { method = \"mistake-{t}\", teacher = \"mistake:t={t}\", acting = \"p\", "
               "intention = \"known\" },\n"
               "  { method = \"early-b{budget}\", teacher = \"early\", acting = \"p\", "
               "budget = [5, 50] },\n"
               "]\n"
               "exclude = [{ panel = \"high\", method = \"early-b5\" }]\n");
  EXPECT_EQ(ArmNames(c), (std::vector<std::string>{"low/none", "low/mistake-100", "low/early-b5",
                                                   "low/early-b50", "high/none", "high/mistake-200",
                                                   "high/early-b50"}));
  EXPECT_EQ(c.arms[0].trial.teacher, "none");
  EXPECT_EQ(c.arms[0].acting, "");
  EXPECT_EQ(c.arms[5].trial.teacher, "mistake:t=200");
  EXPECT_EQ(IntentionName(c.arms[5].trial.intention), "known");
  EXPECT_EQ(c.arms[5].trial.student.text, "sarsa:custom");
  // variables are not arm keys: the resolved config has only what an [[arm]] could say
  EXPECT_EQ(c.resolved_text.find("method"), std::string::npos);
  EXPECT_EQ(c.resolved_text.find("matrix"), std::string::npos);
}

TEST(ArmMatrixTest, ArmsAndBlocksKeepFileOrderAndEqualTheHandWrittenFile) {
  TempDir dir;
  const ExperimentConfig m = LoadText(dir, std::string(kHeader) +
                                               "[[arm]]\nname = \"first\"\n"
                                               "[[matrix]]\nname = \"b{budget}\"\n"
                                               "teacher = \"early\"\nacting = \"p\"\n"
                                               "budget = [1, 2]\n"
                                               "[[arm]]\nname = \"last\"\nbudget = 7\n"
                                               "[[matrix]]\nname = \"{{{x}}}\"\nx = [\"a\"]\n");
  const ExperimentConfig h =
      LoadText(dir, std::string(kHeader) +
                        "[[arm]]\nname = \"first\"\n"
                        "[[arm]]\nname = \"b1\"\nteacher = \"early\"\nacting = \"p\"\nbudget = 1\n"
                        "[[arm]]\nname = \"b2\"\nteacher = \"early\"\nacting = \"p\"\nbudget = 2\n"
                        "[[arm]]\nname = \"last\"\nbudget = 7\n"
                        "[[arm]]\nname = \"{a}\"\n");
  EXPECT_EQ(ArmNames(m), (std::vector<std::string>{"first", "b1", "b2", "last", "{a}"}));
  ExpectSamePlans(h, m);
}

TEST(ArmMatrixTest, ScalesAndOverridesApplyToExpandedArms) {
  TempDir dir;
  const std::string text = std::string(kHeader) +
                           "[[matrix]]\nname = \"b{budget}\"\nteacher = \"early\"\n"
                           "acting = \"p\"\nbudget = [1, 2]\n"
                           "[scale.small]\n\"arm.budget\" = 9\n";
  const ExperimentConfig c = LoadText(dir, text, "small", {"arm.b2.budget=4"});
  ASSERT_EQ(c.arms.size(), 2u);
  EXPECT_EQ(c.arms[0].trial.budget, 9);
  EXPECT_EQ(c.arms[1].trial.budget, 4);
  EXPECT_EQ(c.arms[1].name, "b2");  // names come from the file's values, before any override
  EXPECT_EQ(ErrorOf([&] { LoadText(dir, text, "", {"matrix.budget=3"}); }),
            "override 'matrix.budget=3': 'matrix.budget': a [[matrix]] is expanded into its arms "
            "before scales and overrides apply: set the arms' keys instead (arm.KEY, or "
            "arm.NAME.KEY for one arm)");
}

// [[teacher_matrix]]: the [[teacher]] tables it abbreviates, in file order among the
// hand-written ones, each usable by name from an arm (here, from an arm matrix).
TEST(ArmMatrixTest, TeacherMatricesEqualTheirHandWrittenTeachers) {
  TempDir dir;
  const std::string first =
      "[[teacher]]\nname = \"first\"\nkind = \"zimmer\"\nintention = \"known\"\nacting = \"p\"\n";
  const ExperimentConfig m = LoadText(
      dir,
      std::string(kHeader) + first +
          "[[teacher_matrix]]\nname = \"{kind}-b{budget}\"\nacting = \"p\"\nintention = \"known\"\n"
          "kind = [\"qteach-off\", \"zimmer\"]\nbudget = [5, 50]\nsessions = 3\n"
          "[[matrix]]\nname = \"{t}-b{budget}\"\nacting = \"p\"\nintention = \"known\"\n"
          "learned = \"{t}-b{budget}\"\nteacher = \"{t}\"\n"
          "t = [\"qteach-off\", \"zimmer\"]\nbudget = [5, 50]\n");
  std::string hand = std::string(kHeader) + first;
  const std::vector<std::string> kinds = {"qteach-off", "zimmer"}, budgets = {"5", "50"};
  for (const std::string& kind : kinds)
    for (const std::string& budget : budgets)
      hand += "[[teacher]]\nname = \"" + kind + "-b" + budget +
              "\"\nacting = \"p\"\nintention = \"known\"\nkind = \"" + kind +
              "\"\nbudget = " + budget + "\nsessions = 3\n";
  for (const std::string& kind : kinds)
    for (const std::string& budget : budgets)
      hand += "[[arm]]\nname = \"" + kind + "-b" + budget +
              "\"\nacting = \"p\"\nintention = \"known\"\nlearned = \"" + kind + "-b" + budget +
              "\"\nteacher = \"" + kind + "\"\nbudget = " + budget + "\n";
  const ExperimentConfig h = LoadText(dir, hand);
  ASSERT_EQ(m.teachers.size(), 5u);
  EXPECT_EQ(m.teachers[0].name, "first");
  EXPECT_EQ(m.teachers[1].name, "qteach-off-b5");
  EXPECT_EQ(m.teachers[4].name, "zimmer-b50");
  for (std::size_t i = 0; i < m.teachers.size(); ++i) {
    SCOPED_TRACE(m.teachers[i].name);
    const TeacherTrainingSpec &mt = m.teachers[i].training, &ht = h.teachers[i].training;
    EXPECT_EQ(mt.kind, ht.kind);
    EXPECT_EQ(mt.budget, ht.budget);
    EXPECT_EQ(mt.sessions, ht.sessions);
    EXPECT_EQ(mt.options.value_form, ht.options.value_form);
    EXPECT_EQ(mt.epsilon_start, ht.epsilon_start);
  }
  ExpectSamePlans(h, m);
}

class ArmMatrixErrorTest : public ::testing::Test {
 protected:
  std::string ErrorFor(const std::string& block) {
    const std::string path = WriteFile(dir_, "e.toml", std::string(kHeader) + block);
    std::string message = ErrorOf([&] { LoadExperiment(path); });
    for (auto at = message.find(path); at != std::string::npos; at = message.find(path))
      message.replace(at, path.size(), "FILE");
    return message;
  }
  TempDir dir_;
};

// The block starts on line 6, after kHeader's five lines.
TEST_F(ArmMatrixErrorTest, UnknownKeysEmptyListsAndPatternsOfAbsentKeys) {
  EXPECT_EQ(ErrorFor("[[matrix]]\nname = \"{teacher}\"\nteacher = [\"early\"]\nbudgt = 5\n"),
            "FILE:9: matrix[0].budgt: unknown key (expected an arm key: acting, acting_per_trial, "
            "budget, intention, learned, name, panel, student, teacher, update_acting; or a "
            "variable that a {pattern} of the block names)");
  EXPECT_EQ(ErrorFor("[[matrix]]\nname = \"{teacher}\"\nteacher = []\n"),
            "FILE:8: matrix[0].teacher: an empty list (it would make no arms)");
  EXPECT_EQ(ErrorFor("[[matrix]]\nname = \"{studnt}-{teacher}\"\nteacher = [\"none\"]\n"),
            "FILE:7: matrix[0].name: '{studnt}-{teacher}' names studnt, which the block does not "
            "set");
  EXPECT_EQ(ErrorFor("[[matrix]]\nteacher = [\"none\"]\n"),
            "FILE:6: matrix[0].name: missing (required): the arms' name pattern, e.g. "
            "\"{student}-{teacher}\"");
  EXPECT_EQ(ErrorFor("[[matrix]]\nname = \"a{\"\n"),
            "FILE:7: matrix[0].name: 'a{': a '{' that starts no {key} (write {{ for a brace)");
  EXPECT_EQ(ErrorFor("[[matrix]]\nname = \"{name}\"\n"),
            "FILE:7: matrix[0].name: '{name}' names its own key");
  EXPECT_EQ(ErrorFor("[[matrix]]\nname = \"x\"\nbudget = [1, [2]]\n"),
            "FILE:8: matrix[0].budget: expected a list of values or a list of tables, not a mix");
  EXPECT_EQ(ErrorFor("[[matrix]]\nname = \"x\"\nteacher = { a = 1 }\n"),
            "FILE:8: matrix[0].teacher: expected a value or a list (of values or of tables)");
  EXPECT_EQ(ErrorFor("[matrix]\nname = \"x\"\n"), "FILE:6: matrix: expected [[matrix]] tables");
}

TEST_F(ArmMatrixErrorTest, DuplicateNamesNameTheBlockAndTheName) {
  EXPECT_EQ(ErrorFor("[[matrix]]\nname = \"b\"\nbudget = [1, 2]\n"),
            "FILE:7: matrix[0].name: 'b' is made twice by this block");
  EXPECT_EQ(ErrorFor("[[arm]]\nname = \"b1\"\n[[matrix]]\nname = \"b{budget}\"\nbudget = [1]\n"),
            "FILE:9: matrix[0].name: 'b1' is used twice (arm 'b1')");
}

TEST_F(ArmMatrixErrorTest, CombinationsAndExcludes) {
  EXPECT_EQ(ErrorFor("[[matrix]]\nname = \"{x}\"\nbudget = 1\nx = [{ x = \"a\", budget = 2 }]\n"),
            "FILE:9: matrix[0].budget: set twice for one arm (also on line 8)");
  EXPECT_EQ(ErrorFor("[[matrix]]\nname = \"{x}{y}\"\nc = [{ x = \"a\" }, { x = \"b\", y = \"c\" "
                     "}]\n"),
            "FILE:7: matrix[0].name: '{x}{y}' names y, which is not set for every arm (only some "
            "alternatives set it)");
  EXPECT_EQ(ErrorFor("[[matrix]]\nname = \"b{budget}\"\nbudget = [1, 2]\n"
                     "exclude = [{ budget = 3 }]\n"),
            "FILE:9: matrix[0].exclude: matches no arm of the block");
  EXPECT_EQ(ErrorFor("[[matrix]]\nname = \"b{budget}\"\nbudget = [1]\n"
                     "exclude = [{ budgt = 1 }]\n"),
            "FILE:9: matrix[0].exclude: budgt: not a key of the block");
  EXPECT_EQ(ErrorFor("[[matrix]]\nname = \"b{budget}\"\nbudget = [1]\n"
                     "exclude = [{ budget = 1 }]\n"),
            "FILE:6: matrix[0].exclude: excludes every arm of the block");
}

TEST_F(ArmMatrixErrorTest, AnExpandedArmsErrorNamesTheLineOfItsValueAndTheArm) {
  EXPECT_EQ(ErrorFor("[[matrix]]\nname = \"{intention}\"\n"
                     "intention = [\"known\",\n  \"maybe\"]\n"),
            "FILE:9: matrix[0].intention: 'maybe': expected one of known, unknown (arm 'maybe')");
  EXPECT_EQ(ErrorFor("[[matrix]]\nname = \"b{budget}\"\nbudget = [1, -2]\n"),
            "FILE:8: matrix[0].budget: -2: expected 0..100000000 (arm 'b-2')");
  EXPECT_EQ(ErrorFor("[[matrix]]\nname = \"x/{t}\"\nt = [\"..\"]\n"),
            "FILE:7: matrix[0].name: 'x/..': a name may not have a part '..' (arm 'x/..')");
}

TEST_F(ArmMatrixErrorTest, TeacherMatrixErrorsNameTheBlockTheLineAndTheTeacher) {
  EXPECT_EQ(ErrorFor("[[teacher_matrix]]\nname = \"t{budget}\"\nacting = \"p\"\n"
                     "budget = [1, 2]\nbudgt = 3\n"),
            "FILE:10: teacher_matrix[0].budgt: unknown key (expected a teacher key: acting, "
            "acting_state, advice_bins, alpha, budget, budget_feature, budget_tiles, "
            "candidates, episode_bins, epsilon, gamma, gap_feature, horizon, intention, "
            "intention_feature, keep_best, kind, lambda, name, sessions, span, student, "
            "tilings, validation_trials, value_form; or a variable that a {pattern} of the "
            "block names)");
  EXPECT_EQ(ErrorFor("[[teacher_matrix]]\nname = \"t{budget}\"\nacting = \"p\"\n"
                     "budget = [1,\n  0]\n"),
            "FILE:10: teacher_matrix[0].budget: 0: expected 1..100000000 (teacher 't0')");
  EXPECT_EQ(ErrorFor("[[teacher_matrix]]\nname = \"t\"\nacting = \"p\"\nbudget = [1, 2]\n"),
            "FILE:7: teacher_matrix[0].name: 't' is made twice by this block");
}

TEST_F(ArmMatrixErrorTest, TooManyCombinationsAreRefusedBeforeAnyIsMade) {
  std::string list = "[";
  for (int i = 0; i < 100; ++i) list += std::to_string(i) + ",";
  list += "]";
  EXPECT_EQ(ErrorFor("[[matrix]]\nname = \"{a}-{b}-{c}\"\na = " + list + "\nb = " + list +
                     "\nc = " + list + "\n"),
            "FILE:6: matrix[0].name: more than 100000 combinations: split the sweep");
}

}  // namespace
}  // namespace ltt
