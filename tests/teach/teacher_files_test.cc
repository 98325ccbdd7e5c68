#include <gtest/gtest.h>

#include "ltt/core/error.h"
#include "ltt/teach/teacher_file.h"

namespace ltt {
namespace {

TeacherFile Example() {
  TeacherFile f;
  f.config.kind = TeacherKind::kQTeachOn;
  f.config.intention_known = true;
  f.config.horizon = 500;
  f.sessions = 500;
  f.seed = 42;
  f.command = "ltt train-teacher --teacher qteach-on";
  f.mean_session_episodes = 25.5;
  f.bias = 0.25;
  f.weights.assign(static_cast<std::size_t>(f.config.num_weights()), 0.0);
  for (std::size_t i = 0; i < f.weights.size(); ++i)
    f.weights[i] = 0.1 * static_cast<double>(i) - 1.0 / 3.0;
  return f;
}

std::string replace_in(std::string s, const std::string& from, const std::string& to) {
  s.replace(s.find(from), from.size(), to);
  return s;
}

std::string ErrorOf(const std::string& text) {
  try {
    ParseTeacherFile(text, "t.teacher");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(TeacherFileTest, RoundTrip) {
  const TeacherFile f = Example();
  const TeacherFile back = ParseTeacherFile(FormatTeacherFile(f), "mem");
  EXPECT_EQ(back.config.kind, f.config.kind);
  EXPECT_TRUE(back.config.intention_known);
  EXPECT_EQ(back.weights, f.weights);
  EXPECT_EQ(back.bias, f.bias);
  EXPECT_EQ(back.seed, 42u);
  EXPECT_EQ(back.mean_session_episodes, 25.5);
  EXPECT_EQ(FormatTeacherFile(back), FormatTeacherFile(f));
  const std::unique_ptr<LearnedTeacher> t_owner = back.MakeTeacher();
  const LearnedTeacher& t = *t_owner;
  const auto weights = t.q_learner().q().weights();
  EXPECT_EQ(std::vector<double>(weights.begin(), weights.end()), f.weights);
}

TEST(TeacherFileTest, TeachingStateOptionsRoundTripAndOlderFilesLoad) {
  TeacherFile f = Example();
  f.config.gap_scale = 150.0;
  f.config.acting_state = false;
  f.config.budget_feature = false;
  f.config.value_form = TeachingValueForm::kShared;
  f.mean_budget_finish = 4.25;
  f.weights.assign(static_cast<std::size_t>(f.config.num_weights()), 0.5);
  const std::string text = FormatTeacherFile(f);
  EXPECT_NE(text.find("gap-feature 150\n"), std::string::npos);
  EXPECT_NE(text.find("acting-state no\n"), std::string::npos);
  const TeacherFile back = ParseTeacherFile(text, "mem");
  EXPECT_EQ(back.config.gap_scale, 150.0);
  EXPECT_FALSE(back.config.acting_state);
  EXPECT_FALSE(back.config.budget_feature);
  EXPECT_EQ(back.config.value_form, TeachingValueForm::kShared);
  EXPECT_NE(text.find("budget-feature no\n"), std::string::npos);
  EXPECT_NE(text.find("value-form shared\n"), std::string::npos);
  EXPECT_EQ(back.mean_budget_finish, 4.25);
  EXPECT_EQ(back.weights.size(), f.weights.size());
  // a file of the paper's teaching state names none of the options, as files did before
  const std::string plain = FormatTeacherFile(Example());
  EXPECT_EQ(plain.find("gap-feature"), std::string::npos);
  EXPECT_EQ(plain.find("acting-state"), std::string::npos);
  std::string old = plain;
  old.erase(old.find("budget-finish"),
            old.find('\n', old.find("budget-finish")) - old.find("budget-finish") + 1);
  const TeacherFile loaded = ParseTeacherFile(old, "old");
  EXPECT_EQ(loaded.config.gap_scale, 0.0);
  EXPECT_TRUE(loaded.config.acting_state);
  EXPECT_TRUE(loaded.config.budget_feature);
  EXPECT_EQ(loaded.config.value_form, TeachingValueForm::kSeparate);
  EXPECT_NE(
      ErrorOf(replace_in(text, "acting-state no", "acting-state maybe")).find("expected yes or no"),
      std::string::npos);
}

TEST(TeacherFileTest, MalformedFiles) {
  const std::string good = FormatTeacherFile(Example());
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  EXPECT_NE(ErrorOf("ltt-policy 1\n").find("expected 'ltt-teacher 1'"), std::string::npos);
  EXPECT_NE(ErrorOf(good.substr(0, good.size() / 2)).find("truncated"), std::string::npos);
  EXPECT_NE(ErrorOf(replace("kind qteach-on", "kind oracle"))
                .find("expected qteach-off, qteach-on or zimmer"),
            std::string::npos);
  EXPECT_NE(ErrorOf(replace("intention known", "intention unknown"))
                .find("needs the student's intended action"),
            std::string::npos);
  EXPECT_NE(ErrorOf(replace("budget 1000", "budget 0")).find("budget '0'"), std::string::npos);
  EXPECT_NE(ErrorOf(replace("acting-size 7", "acting-size 6")).find("weights, expected"),
            std::string::npos);
  EXPECT_NE(ErrorOf(replace("bias 0.25", "bias nan")).find("not finite"), std::string::npos);
}

TEST(TeacherFileTest, DuplicateKeysAndHugeOrLooseNumbersAreRefused) {
  const std::string good = FormatTeacherFile(Example());
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  EXPECT_NE(ErrorOf(replace("budget 1000\n", "budget 1000\nbudget 10\n"))
                .find(":5: 'budget' given twice (first on line 4)"),
            std::string::npos);
  EXPECT_NE(ErrorOf(replace("bias 0.25", "bias 1e308")).find("bias '1e308' is out of range"),
            std::string::npos);
  EXPECT_NE(ErrorOf(replace("bias 0.25", "bias 0x1p3")).find("bias '0x1p3' is not a number"),
            std::string::npos);
  EXPECT_NE(ErrorOf(replace("horizon 500", "horizon 0x1f4")).find("horizon '0x1f4'"),
            std::string::npos);
}

}  // namespace
}  // namespace ltt

namespace ltt {
namespace {

// The afterstate form with its tiles, f4 one-hot and the candidates' validation scores are
// written, read back and checked (the weight count is the afterstate value's).
TEST(TeacherFileTest, AfterstateTeachersRoundTripWithTheirCandidates) {
  TeacherFile f;
  f.config = DefaultTeachingConfig(TeacherKind::kQTeachOn);
  f.config.intention_known = true;
  f.config.intention_one_hot = true;
  f.config.gap_scale = 47.5;
  f.config.acting_features = 7;
  f.validation_scores = {1800.5, 1850.25, 1700.0};
  f.chosen = 1;
  f.weights.assign(static_cast<std::size_t>(f.config.num_weights()), 0.25);
  // x: f1, f3, f4 one-hot (4), gap, mistake, 7 acting features; 16 tiles of (1 + |x|)
  EXPECT_EQ(f.config.num_weights(), 16 * (1 + 2 + 4 + 2 + 7));
  const std::string text = FormatTeacherFile(f);
  EXPECT_NE(text.find("value-form afterstate\n"), std::string::npos);
  EXPECT_NE(text.find("budget-tiles 16\n"), std::string::npos);
  EXPECT_NE(text.find("intention-feature one-hot\n"), std::string::npos);
  EXPECT_NE(text.find("validation 1800.5 1850.25 1700\nchosen 1\n"), std::string::npos);
  const TeacherFile back = ParseTeacherFile(text, "mem");
  EXPECT_TRUE(back.config.afterstate());
  EXPECT_TRUE(back.config.intention_one_hot);
  EXPECT_EQ(back.validation_scores, f.validation_scores);
  EXPECT_EQ(back.chosen, 1);
  const std::unique_ptr<LearnedTeacher> t_owner = back.MakeTeacher();
  const LearnedTeacher& t = *t_owner;
  EXPECT_EQ(std::vector<double>(t.weights().begin(), t.weights().end()), f.weights);
  // a chosen candidate beyond the scores, or f4 one-hot without the intention, is refused
  std::string bad = text;
  bad.replace(bad.find("chosen 1"), 8, "chosen 3");
  EXPECT_THROW(ParseTeacherFile(bad, "mem"), Error);
  LearnedTeacherConfig c = f.config;
  c.intention_known = false;
  EXPECT_THROW(c.Validate(), Error);
  // Zimmer cannot take the afterstate form: its reward is not known when it decides
  c = DefaultTeachingConfig(TeacherKind::kZimmer);
  c.intention_known = true;
  c.value_form = TeachingValueForm::kAfterstate;
  c.budget_tiles = 4;
  EXPECT_THROW(c.Validate(), Error);
}

}  // namespace
}  // namespace ltt
