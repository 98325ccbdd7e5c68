// The one registry of ltt's names: domains (with their feature views), learning algorithms
// and teachers, read from registry.def. Lookups fail with one error line naming what was
// asked for, the known names and, for a likely typo, the nearest one.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ltt/learn/domain.h"
#include "ltt/learn/learner.h"
#include "ltt/teach/teacher_entry.h"

namespace ltt {

struct LearnerEntry {
  std::string name;
  std::string summary;
  std::function<std::unique_ptr<Learner>(int num_features, const LearnerParams& params,
                                         ValueForm form)>
      make;
};

const std::vector<DomainEntry>& DomainEntries();
const std::vector<LearnerEntry>& LearnerEntries();
const std::vector<TeacherEntry>& TeacherEntries();

std::vector<std::string> DomainNames();
std::vector<std::string> LearnerNames();
std::vector<std::string> TeacherNames();

// `owner` begins the error ("teacher 'x'", "experiments/a.toml:3: domain").
const DomainEntry& FindDomainEntry(const std::string& name, const std::string& owner);
const LearnerEntry& FindLearnerEntry(const std::string& name, const std::string& owner);
const TeacherEntry& FindTeacherEntry(const std::string& name, const std::string& owner);

// Adds an entry at run time, after the built-in ones of registry.def: how a program built
// on ltt (an example, a study of one's own) brings its own teacher, learner or domain
// without editing ltt. Throws when the name is taken. Not thread-safe: register before any
// run starts.
void RegisterDomain(DomainEntry entry);
void RegisterLearner(LearnerEntry entry);
void RegisterTeacher(TeacherEntry entry);

// A learner of a registered algorithm.
std::unique_ptr<Learner> MakeRegisteredLearner(const std::string& algorithm, int num_features,
                                               const LearnerParams& params, ValueForm form = {});

// "NAME[:key=value,...]" -> the domain, its parameters checked against its schema.
std::shared_ptr<const Domain> MakeDomain(const std::string& spec);

// "a, b or c" of a list of names, for error texts.
std::string NameList(const std::vector<std::string>& names);

// Everything registered, with parameters and defaults: what `ltt list` prints.
std::string DescribeRegistry();

}  // namespace ltt
