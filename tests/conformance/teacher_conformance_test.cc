// CheckTeacher: every registered teacher (a learned one trained for two sessions with its
// kind's training defaults first) advises a student on every registered domain through the trial
// code the runner uses, with evaluation games between the training episodes and budgets that do and
// do not run out. A spy between the trial and the teacher sees every consultation and checks that
//   - the teacher is consulted only inside training episodes, at each decision in order,
//     while budget is left, with the budget it has truly left: evaluation games never
//     reach it (an advised evaluation game would restart the decisions without a new
//     training episode);
//   - the advice it gives is the advice the trial counts, per episode and in total, and
//     never more than the budget;
//   - while budget is left it is consulted at every decision of a training episode;
//   - after each decision it was asked about or shown, and before anything else, it hears
//     which action was executed (AfterDecision): the acting policy's greedy one when it
//     advised.
// The tests enumerate the registry: a new teacher is checked by being registered.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "ltt/registry/registry.h"
#include "ltt/registry/teacher_spec.h"
#include "ltt/run/trial.h"
#include "ltt/teach/learned_teacher.h"
#include "train_acting.h"

namespace ltt {
namespace {

class SpyTeacher final : public Teacher {
 public:
  SpyTeacher(std::unique_ptr<Teacher> inner, int budget)
      : inner_(std::move(inner)), budget_(budget) {}

  std::string name() const override { return inner_->name(); }
  bool needs_intention() const override { return inner_->needs_intention(); }
  bool observes_whole_run() const override { return inner_->observes_whole_run(); }
  bool observes_decisions_after_budget() const override {
    return inner_->observes_decisions_after_budget();
  }
  void ObserveDecision(const AdviceContext& c) override {
    if (c.budget_left != 0) Violation("shown a decision after the budget with budget left");
    Shown(c, false);
    inner_->ObserveDecision(c);
  }
  void AfterDecision(int executed, bool advised) override {
    if (!pending_) Violation("told of a decision it was not shown");
    if (advised != pending_advised_) Violation("told the advice was otherwise than it said");
    if (executed < 0 || executed >= pending_actions_)
      Violation("told of an action " + std::to_string(executed) + " the state does not have");
    if (advised && executed != pending_best_)
      Violation("advised, and another action than the acting policy's greedy one executed");
    pending_ = false;
    inner_->AfterDecision(executed, advised);
  }
  void BeginStudentEpisode(int episode) override {
    if (in_episode_) Violation("a training episode began inside another");
    if (episode <= episode_) Violation("training episode " + std::to_string(episode) + " again");
    in_episode_ = true;
    episode_ = episode;
    next_step_ = 0;
    inner_->BeginStudentEpisode(episode);
  }
  bool ShouldAdvise(const AdviceContext& c, Rng& rng) override {
    const std::string at = " (episode " + std::to_string(c.student_episode) + ", step " +
                           std::to_string(c.episode_step) + ")";
    if (!in_episode_) Violation("consulted outside a training episode" + at);
    if (c.student_episode != episode_) Violation("consulted for another episode" + at);
    if (c.episode_step != next_step_)
      Violation("consulted at decision " + std::to_string(c.episode_step) + ", expected " +
                std::to_string(next_step_) + ": a game the teacher was not told of" + at);
    if (c.budget_total != budget_) Violation("told of another budget" + at);
    if (c.budget_left != budget_ - given_) Violation("told a wrong budget left" + at);
    if (c.budget_left <= 0) Violation("consulted with no budget left" + at);
    next_step_ = c.episode_step + 1;
    const bool advise = inner_->ShouldAdvise(c, rng);
    Shown(c, advise);
    Grow();
    ++consulted_[static_cast<std::size_t>(episode_)];
    if (advise) {
      ++given_;
      ++advised_[static_cast<std::size_t>(episode_)];
    }
    return advise;
  }
  void AfterStudentStep(double reward, bool episode_end) override {
    if (pending_) Violation("a step followed a decision before AfterDecision");
    inner_->AfterStudentStep(reward, episode_end);
  }
  void EndStudentEpisode(double score) override {
    if (!in_episode_) Violation("a training episode ended that had not begun");
    in_episode_ = false;
    inner_->EndStudentEpisode(score);
  }
  void EndSession() override {
    if (ended_) Violation("the session ended twice");
    ended_ = true;
    inner_->EndSession();
  }

  // per training episode: the decisions consulted on, the advice given
  int Consulted(std::size_t e) const { return e < consulted_.size() ? consulted_[e] : 0; }
  int Advised(std::size_t e) const { return e < advised_.size() ? advised_[e] : 0; }
  int given() const { return given_; }
  const std::vector<std::string>& violations() const { return violations_; }

 private:
  void Grow() {
    const auto n = static_cast<std::size_t>(episode_ + 1);
    if (consulted_.size() < n) consulted_.resize(n, 0);
    if (advised_.size() < n) advised_.resize(n, 0);
  }
  // a decision the teacher saw: AfterDecision must come next
  void Shown(const AdviceContext& c, bool advised) {
    if (pending_) Violation("a decision shown before the last one's AfterDecision");
    pending_ = true;
    pending_advised_ = advised;
    pending_actions_ = c.acting.num_actions();
    pending_best_ = c.values.best;
  }
  void Violation(const std::string& what) {
    if (violations_.size() < 5) violations_.push_back(what);
  }

  std::unique_ptr<Teacher> inner_;
  int budget_;
  int episode_ = -1, next_step_ = 0, given_ = 0;
  bool in_episode_ = false, ended_ = false;
  bool pending_ = false, pending_advised_ = false;
  int pending_actions_ = 0, pending_best_ = 0;
  std::vector<int> consulted_, advised_;
  std::vector<std::string> violations_;
};

std::vector<std::string> TeacherNamesOfTheRegistry() { return TeacherNames(); }

class TeacherConformanceTest : public ::testing::TestWithParam<std::string> {};

TEST_P(TeacherConformanceTest, NeverExceedsTheBudgetNorAdvisesAnEvaluationGame) {
  const TeacherEntry& entry = FindTeacherEntry(GetParam(), "test");
  int runs = 0;
  for (const DomainEntry& d : DomainEntries()) {
    const std::shared_ptr<const Domain> domain = MakeDomain(d.name);
    const Policy acting = examples::TrainActing(*domain, domain->default_view(), 7, 3);
    // the other test checks that a dense-only teacher refuses a sparse view
    const ViewInfo* acting_view = domain->FindView(acting.features);
    ASSERT_NE(acting_view, nullptr);
    if (entry.dense_acting && acting_view->sparse) continue;
    // a budget spent within the run, and one that lasts
    for (const int budget : {25, 1'000'000}) {
      SCOPED_TRACE(d.name + ", budget " + std::to_string(budget));
      TrialSpec c;
      c.domain = domain;
      c.student = StudentSpec::Parse(domain->default_student(), *domain);
      c.acting = &acting;
      c.budget = budget;
      c.intention = IntentionOf(entry.needs_intention);
      c.protocol.episodes = 6;
      c.protocol.eval_every = 2;
      c.protocol.eval_games = 2;
      TeacherFile learned;
      if (entry.learned) {
        TeacherTrainingSpec tc;
        tc.domain = domain;
        tc.student = c.student;
        tc.kind = entry.name;
        tc.acting = &acting;
        tc.options = DefaultTeachingConfig(ParseTeacherKind(entry.name));
        tc.sessions = 2;
        tc.horizon = 2;
        tc.zimmer_span = 2;
        tc.budget = budget;
        tc.intention = IntentionOf(entry.needs_intention);
        learned = TrainLearnedTeacher(tc, 5);
      }
      SpyTeacher spy(MakeTeacher(ParseTeacherSpec(entry.name), entry.learned ? &learned : nullptr),
                     budget);
      TrialParts parts;
      parts.teacher = &spy;
      const TeachingTrialResult r = RunTrial(c, 11, parts);
      ++runs;
      for (const std::string& v : spy.violations()) ADD_FAILURE() << v;
      EXPECT_GE(r.curve.size(), 3u) << "too few evaluation games to check";
      ASSERT_EQ(r.episodes.size(), 6u);
      EXPECT_EQ(r.advice_used, spy.given());
      EXPECT_LE(r.advice_used, budget);
      EXPECT_GE(r.advice_used, 0);
      int given_before = 0;
      for (std::size_t e = 0; e < r.episodes.size(); ++e) {
        SCOPED_TRACE("training episode " + std::to_string(e));
        EXPECT_EQ(r.episodes[e].advice, spy.Advised(e));
        EXPECT_LE(spy.Consulted(e), r.episodes[e].length);
        // with budget left at the episode's end, every one of its decisions was shown
        given_before += spy.Advised(e);
        if (given_before < budget) {
          EXPECT_EQ(spy.Consulted(e), r.episodes[e].length);
        }
      }
      if (budget == 25 && entry.name == "early") {
        EXPECT_EQ(r.advice_used, 25);
      }
      if (entry.name == "none") {
        EXPECT_EQ(r.advice_used, 0);
      }
      EXPECT_TRUE(std::isfinite(r.average_score));
    }
  }
  EXPECT_GT(runs, 0) << entry.name << " ran on no domain";
}

// gtest names allow letters, digits and '_' only
std::string TeacherTestName(const ::testing::TestParamInfo<std::string>& param) {
  std::string name;
  for (const char c : param.param) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Registry, TeacherConformanceTest,
                         ::testing::ValuesIn(TeacherNamesOfTheRegistry()), TeacherTestName);

}  // namespace
}  // namespace ltt
