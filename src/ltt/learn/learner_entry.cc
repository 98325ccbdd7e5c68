#include "ltt/learn/learner_entry.h"

#include "ltt/core/named_entries.h"

namespace ltt {

#define LTT_DOMAIN(entry)
#define LTT_LEARNER(entry) LearnerEntry entry##Entry();
#define LTT_TEACHER(entry)
#include "ltt/registry/registry.def"
#undef LTT_DOMAIN
#undef LTT_LEARNER
#undef LTT_TEACHER

namespace {

std::vector<LearnerEntry>& MutableLearners() {
  static std::vector<LearnerEntry> entries = {
#define LTT_DOMAIN(entry)
#define LTT_LEARNER(entry) entry##Entry(),
#define LTT_TEACHER(entry)
#include "ltt/registry/registry.def"
#undef LTT_DOMAIN
#undef LTT_LEARNER
#undef LTT_TEACHER
  };
  return entries;
}

}  // namespace

const std::vector<LearnerEntry>& LearnerEntries() { return MutableLearners(); }
std::vector<std::string> LearnerNames() { return EntryNames(LearnerEntries()); }

const LearnerEntry& FindLearnerEntry(const std::string& name, const std::string& owner) {
  return FindEntry(LearnerEntries(), name, owner, "learner");
}

void RegisterLearner(LearnerEntry entry) {
  AddEntry(MutableLearners(), std::move(entry), "learner");
}

}  // namespace ltt
