// The new-teacher example (docs/extending.md): registers the paced teacher at run time and
// runs it through RunTrial on Pac-Man and on the gridworld, as `ltt teach` would, checking
// that it spends within its pace and never beyond the budget. Exits non-zero on a failure.
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "../common/check.h"
#include "../common/train_acting.h"
#include "ltt/core/error.h"
#include "ltt/registry/registry.h"
#include "ltt/registry/teacher_spec.h"
#include "ltt/run/trial.h"
#include "paced_teacher.h"

namespace ltt::examples {
namespace {

constexpr int kBudget = 60;
constexpr int kEpisodes = 4;

void TeachOn(const std::string& domain_name, const std::string& student, Checks& checks) {
  std::cout << domain_name << ", student " << student << ":\n";
  const std::shared_ptr<const Domain> domain = MakeDomain(domain_name);
  const Policy acting = TrainActing(*domain, domain->default_view(), 5);
  TrialSpec c;
  c.domain = domain;
  c.student = StudentSpec::Parse(student, *domain);
  c.teacher = "paced:p=0.5,episodes=" + std::to_string(kEpisodes);
  c.acting = &acting;
  c.budget = kBudget;
  c.protocol.episodes = kEpisodes;
  c.protocol.eval_every = kEpisodes;
  c.protocol.eval_games = 1;
  const TeachingTrialResult r = RunTrial(c, 3);
  std::cout << "  advice used " << r.advice_used << " of " << kBudget << "\n";
  checks.Expect(r.advice_used <= kBudget, "advice used <= budget");
  checks.Expect(r.advice_used > 0, "some advice given");
  checks.Expect(static_cast<int>(r.episodes.size()) == kEpisodes, "every episode ran");
  checks.Expect(std::isfinite(r.average_score), "the score is finite");
  // the pace: after episode e, at most ceil(B (e + 1) / E) spent
  int spent = 0;
  bool paced = true;
  for (int e = 0; e < kEpisodes; ++e) {
    spent += r.episodes[static_cast<std::size_t>(e)].advice;
    paced = paced && spent <= (kBudget * (e + 1) + kEpisodes - 1) / kEpisodes;
  }
  checks.Expect(paced, "no episode ran ahead of the even pace");
}

void CheckSchema(Checks& checks) {
  // the schema checks parameters before any run: a bad one is an error naming the key
  try {
    ParseTeacherSpec("paced:p=2");
    checks.Expect(false, "paced:p=2 is refused");
  } catch (const Error& e) {
    checks.Expect(std::string(e.what()).find("p=2") != std::string::npos, "paced:p=2 is refused");
  }
  checks.Expect(DescribeRegistry().find("paced:") != std::string::npos,
                "`ltt list`'s table shows the teacher");
}

}  // namespace
}  // namespace ltt::examples

int main() {
  using namespace ltt::examples;
  Checks checks;
  try {
    ltt::RegisterTeacher(PacedTeacherEntry());
    CheckSchema(checks);
    TeachOn("pacman", "sarsa:custom", checks);
    TeachOn("gridworld", "sarsa:table", checks);
  } catch (const std::exception& e) {
    std::cout << "error: " << e.what() << "\n";
    return 1;
  }
  return checks.Status();
}
