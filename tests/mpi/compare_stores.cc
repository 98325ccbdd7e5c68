// ltt_compare_stores A B: exit 0 when two stores hold the same config, records and artifacts,
// ignoring each trial's wall time; otherwise print the first difference and exit 1.
// Records are compared through their wire encoding, which is exact for every double (NaN
// included, which == would call different from itself).
#include <cstdio>
#include <string>

#include "ltt/core/error.h"
#include "ltt/run/job_wire.h"
#include "ltt/store/result_store.h"

namespace {

int Differ(const std::string& what) {
  std::fprintf(stderr, "stores differ: %s\n", what.c_str());
  return 1;
}

std::string Key(ltt::TrialRecord r) {
  r.seconds = 0;
  return ltt::EncodeJobOutput({std::move(r), "", ""});
}

int Compare(const std::string& path_a, const std::string& path_b) {
  const ltt::ResultStore a = ltt::ResultStore::OpenReadOnly(path_a);
  const ltt::ResultStore b = ltt::ResultStore::OpenReadOnly(path_b);
  if (a.manifest().config_hash != b.manifest().config_hash ||
      a.manifest().config_text != b.manifest().config_text)
    return Differ("config " + a.manifest().config_hash + " vs " + b.manifest().config_hash);
  const std::vector<ltt::TrialRecord> ra = a.Load(), rb = b.Load();
  if (ra.size() != rb.size())
    return Differ(std::to_string(ra.size()) + " vs " + std::to_string(rb.size()) + " records");
  for (std::size_t i = 0; i < ra.size(); ++i)
    if (Key(ra[i]) != Key(rb[i]))
      return Differ("record " + ra[i].arm + " #" + std::to_string(ra[i].trial));
  if (a.ArtifactNames() != b.ArtifactNames()) return Differ("artifact names");
  for (const std::string& name : a.ArtifactNames())
    if (a.GetArtifact(name) != b.GetArtifact(name)) return Differ("artifact " + name);
  std::printf("stores agree: %zu records, %zu artifacts\n", ra.size(), a.ArtifactNames().size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: ltt_compare_stores STORE_A STORE_B\n");
    return 2;
  }
  try {
    return Compare(argv[1], argv[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ltt_compare_stores: error: %s\n", e.what());
    return 2;
  }
}
