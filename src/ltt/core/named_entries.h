// Lists of named entries (domains, learners, teachers): their names, a lookup that fails with
// one error line naming the known names and a likely typo, and adding one with a fresh name.
#pragma once

#include <string>
#include <vector>

#include "ltt/core/error.h"
#include "ltt/core/nearest_name.h"

namespace ltt {

// "a, b or c" of a list of names, for error texts.
std::string NameList(const std::vector<std::string>& names);

template <typename Entry>
std::vector<std::string> EntryNames(const std::vector<Entry>& entries) {
  std::vector<std::string> names;
  for (const Entry& e : entries) names.push_back(e.name);
  return names;
}

// `owner` begins the error ("teacher 'x'", "experiments/a.toml:3: domain"); `what` names the
// kind of entry ("learner").
template <typename Entry>
const Entry& FindEntry(const std::vector<Entry>& entries, const std::string& name,
                       const std::string& owner, const std::string& what) {
  for (const Entry& e : entries)
    if (e.name == name) return e;
  const std::vector<std::string> names = EntryNames(entries);
  const auto near = NearestName(name, names);
  throw Error(owner + ": unknown " + what + " '" + Shorten(name) + "' (expected one of " +
              NameList(names) + ")" + (near ? "; did you mean '" + *near + "'?" : ""));
}

template <typename Entry>
void AddEntry(std::vector<Entry>& entries, Entry entry, const std::string& what) {
  if (entry.name.empty() || !entry.make)
    throw Error("registering a " + what + ": it needs a name and a factory");
  for (const Entry& e : entries)
    if (e.name == entry.name)
      throw Error("registering " + what + " '" + entry.name + "': the name is taken");
  entries.push_back(std::move(entry));
}

}  // namespace ltt
