#include "ltt/registry/registry.h"

#include <sstream>

#include "ltt/core/error.h"
#include "ltt/core/named_entries.h"
#include "ltt/learn/make_learner.h"

namespace ltt {

#define LTT_DOMAIN(entry) DomainEntry entry##Entry();
#include "ltt/registry/domains.def"  // generated from LTT_DOMAINS
#undef LTT_DOMAIN
#define LTT_TEACHER(entry) TeacherEntry entry##Entry();
#include "ltt/registry/registry.def"
#undef LTT_TEACHER

std::vector<DomainEntry>& MutableDomains() {
  static std::vector<DomainEntry> entries = {
#define LTT_DOMAIN(entry) entry##Entry(),
#include "ltt/registry/domains.def"
#undef LTT_DOMAIN
  };
  return entries;
}

std::vector<TeacherEntry>& MutableTeachers() {
  static std::vector<TeacherEntry> entries = {
#define LTT_TEACHER(entry) entry##Entry(),
#include "ltt/registry/registry.def"
#undef LTT_TEACHER
  };
  return entries;
}

const std::vector<DomainEntry>& DomainEntries() { return MutableDomains(); }
const std::vector<TeacherEntry>& TeacherEntries() { return MutableTeachers(); }

void RegisterDomain(DomainEntry entry) { AddEntry(MutableDomains(), std::move(entry), "domain"); }
void RegisterTeacher(TeacherEntry entry) {
  AddEntry(MutableTeachers(), std::move(entry), "teacher");
}

std::unique_ptr<Learner> MakeRegisteredLearner(const std::string& algorithm, int num_features,
                                               const LearnerParams& params, ValueForm form) {
  return MakeLearner(algorithm, num_features, params, form);
}

std::vector<std::string> DomainNames() { return EntryNames(DomainEntries()); }
std::vector<std::string> TeacherNames() { return EntryNames(TeacherEntries()); }

const DomainEntry& FindDomainEntry(const std::string& name, const std::string& owner) {
  return FindEntry(DomainEntries(), name, owner, "domain");
}
const TeacherEntry& FindTeacherEntry(const std::string& name, const std::string& owner) {
  return FindEntry(TeacherEntries(), name, owner, "teacher");
}

std::shared_ptr<const Domain> MakeDomain(const std::string& spec) {
  const std::string owner = "domain '" + Shorten(spec) + "'";
  const auto [name, given] = SplitNameAndParams(owner, spec);
  const DomainEntry& entry = FindDomainEntry(name, owner);
  const ParamValues params = ParseParams(owner, given, entry.params);
  return entry.make(params);
}

FileDomainLookup FileDomains() {
  return [](const std::string& name) -> std::shared_ptr<const Domain> {
    for (const DomainEntry& entry : DomainEntries()) {
      if (entry.name != name) continue;
      std::shared_ptr<const Domain> domain = entry.make(ParamValues(&entry.params, {}));
      return domain->views_fixed() ? domain : nullptr;
    }
    return nullptr;
  };
}

std::string DescribeRegistry() {
  std::ostringstream out;
  out << "Domains (--domain NAME[:key=value,...], experiment key `domain`):\n";
  for (const DomainEntry& d : DomainEntries()) {
    out << "  " << d.name << ": " << d.summary << "\n" << DescribeParams(d.params, "      ");
    const auto domain = d.make(ParamValues(&d.params, {}));
    for (const ViewInfo& v : domain->views())
      out << "    view " << v.name << " (" << v.features << (v.sparse ? " sparse" : "")
          << " features" << (v.name == domain->default_view() ? ", the default" : "")
          << "): " << v.summary << "\n";
    out << "    episodes end after " << domain->episode_limit() << " decisions\n";
  }
  out << "\nLearners (students ALGORITHM:VIEW[:key=value,...], acting policies):\n";
  for (const LearnerEntry& l : LearnerEntries()) {
    const LearnerParams& p = l.defaults;
    out << "  " << l.name << ": " << l.summary << "\n      defaults alpha=" << p.alpha
        << " epsilon=" << p.epsilon << " gamma=" << p.gamma << " lambda=" << p.lambda
        << " beta=" << p.beta << "\n";
  }
  out << "\nTeachers (NAME[:key=value,...]):\n";
  for (const TeacherEntry& t : TeacherEntries()) {
    out << "  " << t.name << ": " << t.summary;
    if (t.needs_intention) out << " [needs intention = known]";
    if (t.learned) out << " [learned]";
    if (t.dense_acting) out << " [dense acting views only]";
    out << "\n" << DescribeParams(t.params, "      ");
  }
  return out.str();
}

}  // namespace ltt
