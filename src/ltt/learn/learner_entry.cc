#include "ltt/learn/learner_entry.h"

#include "ltt/core/named_entries.h"

namespace ltt {

#define LTT_LEARNER(entry) LearnerEntry entry##Entry();
#include "ltt/learn/learners.def"
#undef LTT_LEARNER

namespace {

std::vector<LearnerEntry>& MutableLearners() {
  static std::vector<LearnerEntry> entries = {
#define LTT_LEARNER(entry) entry##Entry(),
#include "ltt/learn/learners.def"
#undef LTT_LEARNER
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
