// A results store as columns: the manifest, the config text, and the trials, episodes and
// curves of every stored trial, read through the store's read-only opening (nothing is
// written to the file or beside it). The Python package turns the columns into numpy
// structured arrays (ltt/_store.py).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "bindings.h"
#include "ltt/core/error.h"
#include "ltt/store/result_store.h"

namespace py = pybind11;

namespace ltt::python {
namespace {

py::object JsonValue(const nlohmann::json& j) {
  if (j.is_null()) return py::none();
  if (j.is_boolean()) return py::bool_(j.get<bool>());
  if (j.is_number_integer()) return py::int_(j.get<std::int64_t>());
  if (j.is_number_unsigned()) return py::int_(j.get<std::uint64_t>());
  if (j.is_number()) return py::float_(j.get<double>());
  if (j.is_string()) return py::str(j.get<std::string>());
  return py::str(j.dump());  // nested values, as the CSV export writes them
}

template <typename T>
py::array_t<T> Array(const std::vector<T>& values) {
  py::array_t<T> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

py::dict LoadStoreColumns(const std::string& path) {
  // a missing file is named as such: opening it read-only would report it as not a store
  if (!std::filesystem::exists(path))
    throw py::value_error("result store " + path + ": no such file");
  std::vector<TrialRecord> records;
  Manifest manifest;
  std::vector<std::string> artifacts;
  {
    py::gil_scoped_release unlocked;
    const ResultStore store = ResultStore::OpenReadOnly(path);
    manifest = store.manifest();
    records = store.Load();
    artifacts = store.ArtifactNames();
  }
  py::dict out;
  py::dict m;
  m["config_hash"] = manifest.config_hash;
  m["ltt_version"] = manifest.ltt_version;
  m["git_commit"] = manifest.git_commit;
  m["created_at"] = manifest.created_at;
  m["shard_index"] = manifest.shard_index;
  m["shard_count"] = manifest.shard_count;
  m["merged_shards"] = manifest.merged_shards;
  out["manifest"] = m;
  out["config"] = manifest.config_text;
  out["artifacts"] = artifacts;

  // trials: fixed columns, then one column per summary key present in any trial (None where
  // a trial lacks it), as the CSV export's trials.csv has them
  std::vector<std::string> t_arm, t_error;
  std::vector<std::int32_t> t_trial;
  std::vector<std::uint64_t> t_seed;
  std::vector<bool> t_failed;
  std::vector<double> t_seconds;
  std::map<std::string, py::list> summary;
  for (const TrialRecord& r : records)
    for (const auto& [key, value] : r.summary.items()) summary.emplace(key, py::list());
  std::vector<std::string> e_arm, c_arm;
  std::vector<std::int32_t> e_trial, e_episode, e_length, e_advice, c_trial, c_point, c_episodes,
      c_advice;
  std::vector<double> e_score, c_mean, c_sd;
  for (const TrialRecord& r : records) {
    t_arm.push_back(r.arm);
    t_trial.push_back(r.trial);
    t_seed.push_back(r.seed);
    t_failed.push_back(r.failed);
    t_error.push_back(r.error);
    t_seconds.push_back(r.seconds);
    for (auto& [key, column] : summary)
      column.append(r.summary.contains(key) ? JsonValue(r.summary[key]) : py::none());
    for (const EpisodeRecord& e : r.episodes) {
      e_arm.push_back(r.arm);
      e_trial.push_back(r.trial);
      e_episode.push_back(e.episode);
      e_score.push_back(e.score);
      e_length.push_back(e.length);
      e_advice.push_back(e.advice);
    }
    for (std::size_t i = 0; i < r.curve.size(); ++i) {
      const CurvePoint& p = r.curve[i];
      c_arm.push_back(r.arm);
      c_trial.push_back(r.trial);
      c_point.push_back(static_cast<std::int32_t>(i));
      c_episodes.push_back(p.episodes);
      c_mean.push_back(p.mean_score);
      c_sd.push_back(p.sd_score);
      c_advice.push_back(p.advice_used);
    }
  }
  py::dict trials, episodes, curves, summaries;
  trials["arm"] = t_arm;
  trials["trial"] = Array(t_trial);
  trials["seed"] = Array(t_seed);
  trials["failed"] = t_failed;
  trials["error"] = t_error;
  trials["seconds"] = Array(t_seconds);
  for (auto& [key, column] : summary) summaries[py::str(key)] = column;
  episodes["arm"] = e_arm;
  episodes["trial"] = Array(e_trial);
  episodes["episode"] = Array(e_episode);
  episodes["score"] = Array(e_score);
  episodes["length"] = Array(e_length);
  episodes["advice"] = Array(e_advice);
  curves["arm"] = c_arm;
  curves["trial"] = Array(c_trial);
  curves["point"] = Array(c_point);
  curves["episodes"] = Array(c_episodes);
  curves["mean_score"] = Array(c_mean);
  curves["sd_score"] = Array(c_sd);
  curves["advice_used"] = Array(c_advice);
  out["trials"] = trials;
  out["summary"] = summaries;
  out["episodes"] = episodes;
  out["curves"] = curves;
  return out;
}

}  // namespace

void BindStore(py::module_& m) {
  m.def("_load_store", &LoadStoreColumns, py::arg("path"),
        "The columns of a results store, opened read-only (ltt.load_store builds arrays).");
}

}  // namespace ltt::python
