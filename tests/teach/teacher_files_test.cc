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
  const LearnedTeacher t = back.MakeTeacher();
  EXPECT_EQ(t.q_learner().q().weights(), f.weights);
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

}  // namespace
}  // namespace ltt
