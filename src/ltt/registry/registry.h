// The one registry of ltt's names: domains (with their feature views), learning algorithms
// and teachers, read from registry.def. Lookups fail with one error line naming what was
// asked for, the known names and, for a likely typo, the nearest one.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ltt/learn/domain.h"
#include "ltt/teach/teacher_entry.h"

namespace ltt {

struct LearnerEntry {
  std::string name;
  std::string summary;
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

// "NAME[:key=value,...]" -> the domain, its parameters checked against its schema.
std::shared_ptr<const Domain> MakeDomain(const std::string& spec);

// "a, b or c" of a list of names, for error texts.
std::string NameList(const std::vector<std::string>& names);

// Everything registered, with parameters and defaults: what `ltt list` prints.
std::string DescribeRegistry();

}  // namespace ltt
