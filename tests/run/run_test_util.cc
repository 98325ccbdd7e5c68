#include "run_test_util.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <sstream>

#include "ltt/core/error.h"
#include "ltt/store/result_store.h"

namespace ltt::testing {

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string test = info != nullptr ? info->name() : "none";
  // pid and counter keep parallel ctest processes and repeated tests apart
  path_ =
      std::filesystem::temp_directory_path() /
      ("ltt_run_test_" + test + "_" + std::to_string(getpid()) + "_" + std::to_string(counter++));
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::string WriteFile(const TempDir& dir, const std::string& name, const std::string& text) {
  const std::string path = dir.File(name);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  return path;
}

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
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
