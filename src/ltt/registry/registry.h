// The one registry of ltt's names: domains (with their feature views), learning algorithms
// and teachers, read from registry.def. Lookups fail with one error line naming what was
// asked for, the known names and, for a likely typo, the nearest one. The learning
// algorithms' part (LearnerEntries, FindLearnerEntry, RegisterLearner) is declared in
// ltt/learn/learner_entry.h, included here.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ltt/core/named_entries.h"
#include "ltt/learn/domain.h"
#include "ltt/learn/learner.h"
#include "ltt/learn/learner_entry.h"
#include "ltt/teach/teacher_entry.h"

namespace ltt {

const std::vector<DomainEntry>& DomainEntries();
const std::vector<TeacherEntry>& TeacherEntries();

std::vector<std::string> DomainNames();
std::vector<std::string> TeacherNames();

// `owner` begins the error ("teacher 'x'", "experiments/a.toml:3: domain").
const DomainEntry& FindDomainEntry(const std::string& name, const std::string& owner);
const TeacherEntry& FindTeacherEntry(const std::string& name, const std::string& owner);

// Adds an entry at run time, after the built-in ones of registry.def: how a program built
// on ltt (an example, a study of one's own) brings its own teacher or domain (and, with
// RegisterLearner, learner) without editing ltt. Throws when the name is taken. Not
// thread-safe: register before any run starts.
void RegisterDomain(DomainEntry entry);
void RegisterTeacher(TeacherEntry entry);

// A learner of a registered algorithm (what MakeLearner does; kept for programs that use it).
std::unique_ptr<Learner> MakeRegisteredLearner(const std::string& algorithm, int num_features,
                                               const LearnerParams& params, ValueForm form = {});

// "NAME[:key=value,...]" -> the domain, its parameters checked against its schema.
std::shared_ptr<const Domain> MakeDomain(const std::string& spec);

// How file readers find the domain a file names (ReadPolicy): a registered domain whose
// views are fixed, made with its defaults; null for any other name (a domain with parameters,
// or one not registered, is checked where the file is used).
FileDomainLookup FileDomains();

// Everything registered, with parameters and defaults: what `ltt list` prints.
std::string DescribeRegistry();

}  // namespace ltt
