#include "ltt/registry/registry.h"

#include <sstream>

#include "ltt/core/error.h"
#include "ltt/core/nearest_name.h"
#include "ltt/learn/make_learner.h"

namespace ltt {

#define LTT_DOMAIN(entry) DomainEntry entry##Entry();
#define LTT_LEARNER(name, summary)
#define LTT_TEACHER(entry) TeacherEntry entry##Entry();
#include "ltt/registry/registry.def"
#undef LTT_DOMAIN
#undef LTT_LEARNER
#undef LTT_TEACHER

namespace {

template <typename Entry>
std::vector<std::string> Names(const std::vector<Entry>& entries) {
  std::vector<std::string> names;
  for (const Entry& e : entries) names.push_back(e.name);
  return names;
}

template <typename Entry>
const Entry& Find(const std::vector<Entry>& entries, const std::string& name,
                  const std::string& owner, const std::string& what) {
  for (const Entry& e : entries)
    if (e.name == name) return e;
  const std::vector<std::string> names = Names(entries);
  const auto near = NearestName(name, names);
  throw Error(owner + ": unknown " + what + " '" + Shorten(name) + "' (expected one of " +
              NameList(names) + ")" + (near ? "; did you mean '" + *near + "'?" : ""));
}

}  // namespace

std::vector<DomainEntry>& MutableDomains() {
  static std::vector<DomainEntry> entries = {
#define LTT_DOMAIN(entry) entry##Entry(),
#define LTT_LEARNER(name, summary)
#define LTT_TEACHER(entry)
#include "ltt/registry/registry.def"
#undef LTT_DOMAIN
#undef LTT_LEARNER
#undef LTT_TEACHER
  };
  return entries;
}

std::vector<LearnerEntry>& MutableLearners() {
  static std::vector<LearnerEntry> entries = {
#define LTT_DOMAIN(entry)
#define LTT_LEARNER(name, summary) \
  {name, summary,                  \
   [](int n, const LearnerParams& p, ValueForm f) { return MakeLearner(name, n, p, f); }},
#define LTT_TEACHER(entry)
#include "ltt/registry/registry.def"
#undef LTT_DOMAIN
#undef LTT_LEARNER
#undef LTT_TEACHER
  };
  return entries;
}

std::vector<TeacherEntry>& MutableTeachers() {
  static std::vector<TeacherEntry> entries = {
#define LTT_DOMAIN(entry)
#define LTT_LEARNER(name, summary)
#define LTT_TEACHER(entry) entry##Entry(),
#include "ltt/registry/registry.def"
#undef LTT_DOMAIN
#undef LTT_LEARNER
#undef LTT_TEACHER
  };
  return entries;
}

const std::vector<DomainEntry>& DomainEntries() { return MutableDomains(); }
const std::vector<LearnerEntry>& LearnerEntries() { return MutableLearners(); }
const std::vector<TeacherEntry>& TeacherEntries() { return MutableTeachers(); }

namespace {

template <typename Entry>
void Add(std::vector<Entry>& entries, Entry entry, const std::string& what) {
  if (entry.name.empty() || !entry.make)
    throw Error("registering a " + what + ": it needs a name and a factory");
  for (const Entry& e : entries)
    if (e.name == entry.name)
      throw Error("registering " + what + " '" + entry.name + "': the name is taken");
  entries.push_back(std::move(entry));
}

}  // namespace

void RegisterDomain(DomainEntry entry) { Add(MutableDomains(), std::move(entry), "domain"); }
void RegisterLearner(LearnerEntry entry) { Add(MutableLearners(), std::move(entry), "learner"); }
void RegisterTeacher(TeacherEntry entry) { Add(MutableTeachers(), std::move(entry), "teacher"); }

std::unique_ptr<Learner> MakeRegisteredLearner(const std::string& algorithm, int num_features,
                                               const LearnerParams& params, ValueForm form) {
  params.Validate();
  return FindLearnerEntry(algorithm, "learner").make(num_features, params, form);
}

std::vector<std::string> DomainNames() { return Names(DomainEntries()); }
std::vector<std::string> LearnerNames() { return Names(LearnerEntries()); }
std::vector<std::string> TeacherNames() { return Names(TeacherEntries()); }

const DomainEntry& FindDomainEntry(const std::string& name, const std::string& owner) {
  return Find(DomainEntries(), name, owner, "domain");
}
const LearnerEntry& FindLearnerEntry(const std::string& name, const std::string& owner) {
  return Find(LearnerEntries(), name, owner, "learner");
}
const TeacherEntry& FindTeacherEntry(const std::string& name, const std::string& owner) {
  return Find(TeacherEntries(), name, owner, "teacher");
}

std::shared_ptr<const Domain> MakeDomain(const std::string& spec) {
  const auto colon = spec.find(':');
  const std::string name = spec.substr(0, colon);
  const std::string owner = "domain '" + Shorten(spec) + "'";
  const DomainEntry& entry = FindDomainEntry(name, owner);
  const ParamValues params =
      ParseParams(owner, colon == std::string::npos ? "" : spec.substr(colon + 1), entry.params);
  return entry.make(params);
}

std::string NameList(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return out;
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
  for (const LearnerEntry& l : LearnerEntries()) out << "  " << l.name << ": " << l.summary << "\n";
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
