// The report's sections, one per experiment of the paper (each in its own file).
#pragma once

#include "report/report_common.h"

namespace ltt::report {

// Table "teacherperf" from the store that has the six teachers' acting records (the teachers
// experiment, or advice-quality, which trains the same teachers); `other`, when given, is the
// other store with them, checked to hold the same teachers.
void TeachersSection(const StoreData& source, const StoreData* other, ReportWriter& w);
// Figure "RLearning", and the paper's claims that join it with table "teacherperf".
void AdviceQualitySection(const StoreData& d, ReportWriter& w);
// Figure "RLearningCor".
void TeacherSelectionSection(const StoreData& d, ReportWriter& w);
// The paper's claims about table "perf" for panel "low" or "high" (perf_claims.cc).
void PerfClaims(const StoreData& d, const std::string& level, ReportWriter& w);
// Table "perf", its learning curves and budget use, and any panels the paper does not have.
void AdviceDistributionSection(const StoreData& d, ReportWriter& w);

// The six teachers' acting statistics in a store (arm "acting/<name>"), by [[acting]] name.
struct ActingStats {
  double mean = kNaN, sd = kNaN, cv = kNaN, td = kNaN;
  int games = 0;
};
std::map<std::string, ActingStats> TeacherActing(const StoreData& d);
// Welch's t from two summaries (mean, SD, games): the one-sided p of "a below b"; NaN without
// two games each or any spread.
double WelchLessP(const ActingStats& a, const ActingStats& b);

}  // namespace ltt::report
