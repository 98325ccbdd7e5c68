#include "test_store.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>

#include "ltt/store/result_store.h"
#include "ltt/store/summaries.h"

namespace ltt::testing {

TrialRecord StudentTrial(const std::string& arm, int trial, double score, const std::string& panel,
                         int advice, std::optional<int> budget_finish) {
  TrialRecord r;
  r.arm = arm;
  r.trial = trial;
  r.seed = static_cast<std::uint64_t>(1000 + trial);
  r.curve = {{0, score, 1.0, 0}, {100, score, 1.0, advice}};
  r.episodes = {{0, score, 100, advice}};
  TrialSummary s;
  s.panel = panel.empty() ? "default" : panel;  // the runner's default panel
  s.student = "sarsa";
  s.teacher = arm;
  s.average_score = score;
  s.mean_training_score = score / 2;
  s.advice_used = advice;
  s.budget_finish_episode = budget_finish;
  s.acting_instance = 0;
  r.summary = s.ToJson();
  r.seconds = 0.5;
  return r;
}

TrialRecord FailedTrial(const std::string& arm, int trial) {
  TrialRecord r;
  r.arm = arm;
  r.trial = trial;
  r.failed = true;
  r.error = "student diverged";
  return r;
}

TrialRecord ActingRecord(const std::string& group, int index, double mean, double sd, double cv,
                         double td_error_pct) {
  TrialRecord r;
  r.arm = "acting/" + group;
  r.trial = index;
  ActingSummary s;
  s.group = group;
  s.index = index;
  s.mean = mean;
  s.sd = sd;
  s.cv = cv;
  s.median = mean;
  s.td_error_pct = td_error_pct;
  s.mean_length = 900;
  s.games = 10;
  s.gamma = 0.999;
  s.algorithm = "q";
  r.summary = s.ToJson();
  return r;
}

TrialRecord TeacherRecord(const std::string& name, const std::string& kind, double episodes) {
  TrialRecord r;
  r.arm = "teacher/" + name;
  TeacherSummary s;
  s.name = name;
  s.teacher_kind = kind;
  s.intention = "unknown";
  s.sessions = 2;
  s.mean_session_episodes = episodes;
  s.mean_budget_finish = 1;
  r.summary = s.ToJson();
  return r;
}

std::vector<TrialRecord> ThreeArms() {
  const double a[] = {10, 12, 14, 16, 18};
  const double b_minus_a[] = {1, 2, 0.5, 1.5, 0};
  const double c[] = {30, 31, 29, 35, 33};
  const std::optional<int> finish[] = {200, 300, std::nullopt, 400, std::nullopt};
  std::vector<TrialRecord> records;
  for (int t = 0; t < 5; ++t) {
    const auto i = static_cast<std::size_t>(t);
    records.push_back(StudentTrial("a", t, a[i], "p", 0));
    records.push_back(StudentTrial("b", t, a[i] + b_minus_a[i], "p", 100 + t, finish[i]));
    records.push_back(StudentTrial("c", t, c[i], "p", 50));
  }
  records.push_back(FailedTrial("b", 5));
  return records;
}

void WriteStore(const std::string& path, const std::vector<TrialRecord>& records) {
  Manifest m;
  m.config_text = "[experiment]\nname = \"analysis test\"\n";
  m.config_hash = "feedbeef";
  ResultStore store = ResultStore::Open(path, m);
  for (const TrialRecord& r : records) store.Put(r);
}

}  // namespace ltt::testing
