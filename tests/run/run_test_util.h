// Shared pieces of the experiment-engine tests: a scratch folder per test, experiment files
// written into it, the message of an expected error, and store contents in a form that
// compares runs (without the wall-clock `seconds`, the one field a rerun may change).
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "ltt/run/experiment_config.h"
#include "ltt/store/records.h"
#include "temp_dir.h"

namespace ltt::testing {

// Writes `text` to dir/name and returns the path.
std::string WriteFile(const TempDir& dir, const std::string& name, const std::string& text);

// The message of the ltt::Error that `f` throws, or a note saying it threw none.
std::string ErrorOf(const std::function<void()>& f);

// Writes an experiment file and loads it (with an optional scale and overrides).
ExperimentConfig LoadText(const TempDir& dir, const std::string& text,
                          const std::string& scale = "",
                          const std::vector<std::string>& overrides = {});

// The shipped acting policy, for [[acting]] file = ...
std::string ShippedPolicyPath();

// Every record of a store, with `seconds` zeroed; and its artifacts by name.
std::vector<TrialRecord> RecordsWithoutSeconds(const std::string& store_path);
std::map<std::string, std::string> Artifacts(const std::string& store_path);

}  // namespace ltt::testing
