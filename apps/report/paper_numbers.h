// The paper's published numbers (its tables and the values its text quotes), for side-by-side
// tables.
#pragma once

#include <array>
#include <string_view>

namespace ltt::paper {

struct TeacherQuality {
  std::string_view acting;  // [[acting]] name in experiments/teachers.toml
  std::string_view label;
  double mean, cv, sd;
};
inline constexpr std::array<TeacherQuality, 6> kTeacherQuality = {{
    {"q-gamma-0.9", "Q-learning, gamma 0.9", 3633.78, 0.33, 1189.89},
    {"q-gamma-0.05", "Q-learning, gamma 0.05", 2754.48, 0.44, 1132.77},
    {"q-gamma-0.2", "Q-learning, gamma 0.2", 2668.36, 0.47, 1254.13},
    {"q-gamma-0.999", "Q-learning, gamma 0.999", 2608.04, 0.28, 730.25},
    {"q-gamma-0.6", "Q-learning, gamma 0.6", 2585.26, 0.48, 1240.92},
    {"r-learning", "R-learning, beta 0.0001", 2493.17, 0.28, 698.09},
}};

struct Distribution {
  std::string_view method;  // arm suffix in experiments/advice-distribution.toml
  std::string_view label, intention;
  double low_score, low_session, low_finish;  // NaN-like -1: not applicable
  double high_score, high_session, high_finish;
};
inline constexpr std::array<Distribution, 8> kDistribution = {{
    {"zimmer", "Zimmer", "known", 2145.35, 1000, 17, 3218.05, 1000, 8},
    {"qteach-off-known", "Off-student Q-Teaching", "known", 2103.28, 42, 31, 3235.12, 28, 13},
    {"mistake", "Mistake Correcting", "known", 2086.03, -1, 20, 3429.97, -1, 240},
    {"qteach-on", "On-student Q-Teaching", "known", 2062.30, 25, 4, 3221.75, 22, 11},
    {"qteach-off-unknown", "Off-student Q-Teaching", "not known", 2048.47, 18, 4, 3116.09, 23, 12},
    {"importance", "Importance Advising", "not known", 2026.62, -1, 10, 3162.28, -1, 30},
    {"early", "Early Advising", "not known", 1910.16, -1, 2, 3112.84, -1, 2},
    {"none", "No advice", "-", 1485.01, -1, -1, 3079.66, -1, -1},
}};

// Spearman correlations of figure "RLearningCor" (one-tailed, p < 0.05 where significant).
struct Correlation {
  std::string_view x, y, label;
  double r;                     // the paper's value, or the effect it reports
  std::string_view paper_text;  // the paper's value as printed
  std::string_view claim;
};
inline constexpr std::array<Correlation, 4> kCorrelations = {{
    {"cv", "student", "teacher CV vs student score", -0.3, "-0.3", "negative and significant"},
    {"mean", "student", "teacher mean vs student score", 0.3, "0.3",
     "positive, \"insignificant on the limit\""},
    {"td", "mean", "teacher TD-error % vs teacher mean", -0.66, "-0.66",
     "negative and significant"},
    {"td", "student", "teacher TD-error % vs student score", -0.05, "r < -0.05 (as printed)",
     "no correlation"},
}};

}  // namespace ltt::paper
