#include "run_test_util.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <sstream>

#include "ltt/core/error.h"
#include "ltt/store/result_store.h"

namespace ltt::testing {

std::string WriteFile(const TempDir& dir, const std::string& name, const std::string& text) {
  const std::string path = dir.File(name);
  WriteBytes(path, text);
  return path;
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no ltt::Error thrown)";
}

ExperimentConfig LoadText(const TempDir& dir, const std::string& text, const std::string& scale,
                          const std::vector<std::string>& overrides) {
  return LoadExperiment(WriteFile(dir, "experiment.toml", text), scale, overrides);
}

std::string ShippedPolicyPath() {
  return std::string(LTT_SOURCE_DIR) + "/data/policies/acting-custom-q.policy";
}

std::vector<TrialRecord> RecordsWithoutSeconds(const std::string& store_path) {
  std::vector<TrialRecord> records = ResultStore::OpenReadOnly(store_path).Load();
  for (TrialRecord& r : records) r.seconds = 0;
  return records;
}

std::map<std::string, std::string> Artifacts(const std::string& store_path) {
  const ResultStore store = ResultStore::OpenReadOnly(store_path);
  std::map<std::string, std::string> out;
  for (const std::string& name : store.ArtifactNames()) out[name] = store.GetArtifact(name).value();
  return out;
}

}  // namespace ltt::testing
