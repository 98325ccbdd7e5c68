// The advising session on its own, driven decision by decision as the advised student, `ltt
// watch` and play drive it: the budget is never exceeded, the after-decision hook sees the
// executed action, evaluation episodes never reach the teacher, and the session's boundaries
// (episodes, the end of the session) reach the teacher once each.
#include "ltt/teach/advising_session.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "ltt/core/error.h"

namespace ltt {
namespace {

// Advises at the decisions whose global index is in `advise_at` (or always) and records
// every call the session makes.
class ScriptedTeacher final : public Teacher {
 public:
  std::string name() const override { return "scripted"; }
  bool needs_intention() const override { return needs_intention_; }
  bool observes_whole_run() const override { return whole_run_; }
  bool observes_decisions_after_budget() const override { return after_budget_; }
  void ObserveDecision(const AdviceContext& c) override {
    ++observed;
    EXPECT_EQ(c.budget_left, 0);
  }
  void BeginStudentEpisode(int episode) override {
    log.push_back("begin " + std::to_string(episode));
  }
  bool ShouldAdvise(const AdviceContext& c, Rng& /*rng*/) override {
    contexts.push_back({c.budget_left, c.student_episode, c.episode_step});
    return always_ || asked++ % 2 == 1;
  }
  void AfterDecision(int executed, bool advised) override {
    decided.push_back({executed, advised});
  }
  void AfterStudentStep(double /*reward*/, bool episode_end) override {
    ++steps;
    if (episode_end) log.push_back("last step");
  }
  void EndStudentEpisode(double score) override {
    log.push_back("end " + std::to_string(static_cast<int>(score)));
  }
  void EndSession() override { log.push_back("session"); }

  struct Seen {
    int budget_left, episode, step;
  };
  struct Decided {
    int executed;
    bool advised;
  };
  bool needs_intention_ = false, whole_run_ = false, after_budget_ = false, always_ = false;
  int asked = 0, observed = 0, steps = 0;
  std::vector<Seen> contexts;
  std::vector<Decided> decided;
  std::vector<std::string> log;
};

class AdvisingSessionTest : public ::testing::Test {
 protected:
  AdvisingSessionTest() {
    obs.Reset(3, 1);
    for (int i = 0; i < 3; ++i) obs.set_action(i, i);
    values.num_actions = 3;
    values.q = {1.0, 5.0, 2.0};
    values.best = 1;
    values.worst = 0;
    values.gap = 4.0;
  }

  // One episode of `decisions` decisions in which the learner's own move is action 2: the
  // teacher is shown each decision the session gives it, and the executed action is the
  // advice (values.best) or the learner's move. Returns the advice given.
  int Episode(AdvisingSession& session, int episode, bool evaluation, int decisions) {
    session.BeginEpisode(episode, evaluation);
    int advice = 0;
    for (int d = 0; d < decisions; ++d) {
      int executed = 2;
      if (session.NextDecision() != AdvisingSession::Role::kNone) {
        if (session.Decide(obs, values, std::nullopt, {}, rng)) {
          executed = values.best;
          ++advice;
        }
        session.Executed(executed);
      }
      session.AfterStep(1.0, d + 1 == decisions);
    }
    session.EndEpisode(decisions);
    return advice;
  }

  Observation obs;
  ActingValues values;
  Rng rng{1};
};

TEST_F(AdvisingSessionTest, BudgetIsNeverExceeded) {
  ScriptedTeacher teacher;
  teacher.always_ = true;
  Budget budget(7);
  AdvisingSession session(teacher, budget, false);
  EXPECT_EQ(Episode(session, 0, false, 5), 5);
  EXPECT_EQ(Episode(session, 1, false, 5), 2);  // the budget runs out at the 2nd decision
  EXPECT_EQ(Episode(session, 2, false, 5), 0);
  EXPECT_EQ(budget.used(), 7);
  EXPECT_EQ(session.budget_finish_episode(), 1);
  EXPECT_EQ(session.NextDecision(), AdvisingSession::Role::kNone);
  // asked only while budget was left, each time with what was left
  ASSERT_EQ(teacher.contexts.size(), 7u);
  for (std::size_t i = 0; i < teacher.contexts.size(); ++i)
    EXPECT_EQ(teacher.contexts[i].budget_left, 7 - static_cast<int>(i));
  EXPECT_EQ(teacher.contexts[6].episode, 1);
  EXPECT_EQ(teacher.contexts[6].step, 1);
  // the session ended after the step in which the budget ran out, once; episode 2 never
  // reached the teacher
  EXPECT_EQ(teacher.log, (std::vector<std::string>{"begin 0", "last step", "end 5", "begin 1",
                                                   "session", "end 5"}));
  session.Stop();
  EXPECT_EQ(std::count(teacher.log.begin(), teacher.log.end(), "session"), 1);
}

TEST_F(AdvisingSessionTest, AfterDecisionHookSeesTheExecutedAction) {
  ScriptedTeacher teacher;  // advises at every other decision
  Budget budget(3);
  AdvisingSession session(teacher, budget, false);
  Episode(session, 0, false, 8);
  // shown decisions until the 3rd piece of advice (decision 6), each with its executed action
  ASSERT_EQ(teacher.decided.size(), 6u);
  for (std::size_t i = 0; i < teacher.decided.size(); ++i) {
    const bool advised = i % 2 == 1;
    EXPECT_EQ(teacher.decided[i].advised, advised) << i;
    EXPECT_EQ(teacher.decided[i].executed, advised ? values.best : 2) << i;
  }
  // a decision the teacher was not shown is not reported
  session.Executed(0);
  EXPECT_EQ(teacher.decided.size(), 6u);
}

TEST_F(AdvisingSessionTest, EvaluationEpisodesAreNeverAdvised) {
  ScriptedTeacher teacher;
  teacher.always_ = true;
  teacher.whole_run_ = true;  // even a teacher that observes the whole run
  teacher.after_budget_ = true;
  Budget budget(100);
  AdvisingSession session(teacher, budget, false);
  EXPECT_EQ(Episode(session, 0, true, 4), 0);
  EXPECT_TRUE(teacher.log.empty());
  EXPECT_EQ(teacher.steps, 0);
  EXPECT_EQ(Episode(session, 0, false, 4), 4);
  const std::size_t calls = teacher.log.size();
  EXPECT_EQ(Episode(session, 1, true, 4), 0);  // between training episodes
  EXPECT_EQ(teacher.log.size(), calls);
  EXPECT_EQ(teacher.contexts.size(), 4u);
  EXPECT_EQ(teacher.decided.size(), 4u);
  EXPECT_EQ(teacher.observed, 0);
  EXPECT_EQ(budget.used(), 4);
}

TEST_F(AdvisingSessionTest, TeachersThatObserveTheRunKeepHearingUntilStopped) {
  ScriptedTeacher teacher;
  teacher.always_ = true;
  teacher.whole_run_ = true;
  teacher.after_budget_ = true;
  Budget budget(2);
  AdvisingSession session(teacher, budget, false);
  Episode(session, 0, false, 3);
  Episode(session, 1, false, 3);
  EXPECT_EQ(budget.used(), 2);
  EXPECT_EQ(teacher.contexts.size(), 2u);
  EXPECT_EQ(teacher.observed, 4);         // the decisions after the budget ran out
  EXPECT_EQ(teacher.decided.size(), 6u);  // asked or shown, each hears what was executed
  EXPECT_EQ(teacher.steps, 6);
  EXPECT_EQ(std::count(teacher.log.begin(), teacher.log.end(), "session"), 0);
  session.Stop();
  session.Stop();
  EXPECT_EQ(std::count(teacher.log.begin(), teacher.log.end(), "session"), 1);
  EXPECT_EQ(session.NextDecision(), AdvisingSession::Role::kNone);
  const std::size_t calls = teacher.log.size();
  Episode(session, 2, false, 3);
  EXPECT_EQ(teacher.log.size(), calls);
}

TEST_F(AdvisingSessionTest, IntentionIsRequiredWhereTheTeacherNeedsIt) {
  ScriptedTeacher teacher;
  teacher.needs_intention_ = true;
  Budget budget(1);
  EXPECT_THROW(AdvisingSession(teacher, budget, false), Error);
  const AdvisingSession session(teacher, budget, true);
  EXPECT_TRUE(session.intention_known());
}

TEST_F(AdvisingSessionTest, ZeroBudgetNeverAsks) {
  ScriptedTeacher teacher;
  Budget budget(0);
  AdvisingSession session(teacher, budget, false);
  Episode(session, 0, false, 3);
  EXPECT_TRUE(teacher.contexts.empty());
  EXPECT_TRUE(teacher.decided.empty());
  EXPECT_TRUE(teacher.log.empty());
}

}  // namespace
}  // namespace ltt
