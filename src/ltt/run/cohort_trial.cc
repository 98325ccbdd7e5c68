#include "ltt/run/cohort_trial.h"

#include <optional>
#include <vector>

#include "ltt/core/error.h"
#include "ltt/registry/registry.h"
#include "ltt/registry/teacher_spec.h"

namespace ltt {

CohortResult RunCohortTrial(const TrialSpec& c, int students, BudgetSharing sharing,
                            std::uint64_t seed) {
  if (students < 1 || students > kMostCohortStudents)
    throw Error("students " + std::to_string(students) + ": expected 1.." +
                std::to_string(kMostCohortStudents));
  c.Validate();
  const Domain& domain = *c.domain;
  const TeacherSpec spec = ParseTeacherSpec(c.teacher);
  const bool advising = spec.name != "none";
  if (advising && !c.acting) throw Error("teacher '" + c.teacher + "' needs an acting policy");
  if (spec.needs_intention() && !IsKnown(c.intention))
    throw Error("teacher '" + c.teacher +
                "' needs the student's intended action: set intention = known");
  if (!domain.FindView(c.student.features))
    throw Error("student '" + c.student.text + "': " + domain.name() + " has no view '" +
                c.student.features + "'");
  const Policy* acting_policy = advising ? c.acting : nullptr;
  if (acting_policy && spec.entry && spec.entry->dense_acting &&
      CheckPolicyFits(domain, *acting_policy, "acting policy").sparse)
    throw Error("teacher '" + c.teacher + "' reads the acting policy's feature values, and " +
                domain.name() + "'s view '" + acting_policy->features +
                "' is sparse: use a teacher that reads only Q-values");
  // everything each student owns, alive for the whole run
  const std::size_t n = static_cast<std::size_t>(students);
  std::vector<std::unique_ptr<Environment>> envs(n);
  std::vector<std::unique_ptr<Learner>> learners(n);
  std::vector<std::optional<ActingPolicy>> acting(n);
  std::vector<std::unique_ptr<Teacher>> teachers(n);
  std::vector<CohortMember> members(n);
  for (std::size_t i = 0; i < n; ++i) {
    envs[i] = domain.MakeEnvironment(Views(c.student.features, acting_policy));
    learners[i] = MakeRegisteredLearner(c.student.algorithm, envs[i]->ViewSize(0), c.student.params,
                                        c.student.form);
    CohortMember& m = members[i];
    m.env = envs[i].get();
    m.learner = learners[i].get();
    m.seeds = CohortSeeds(seed, static_cast<int>(i));
    if (acting_policy) {
      acting[i].emplace(MakeActing(domain, *acting_policy, *envs[i]));
      acting[i]->set_learning(c.update_acting);
      teachers[i] = MakeTrialTeacher(c, domain, *envs[i], *acting[i]);
      m.acting = &*acting[i];
      m.teacher = teachers[i].get();
    }
  }
  return RunCohort(members, c.Setup(), sharing);
}

}  // namespace ltt
