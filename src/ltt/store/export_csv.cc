#include "ltt/store/export_csv.h"

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "ltt/core/error.h"
#include "ltt/core/text_file.h"
#include "ltt/store/csv_writer.h"

namespace ltt {
namespace {

using store_detail::CsvWriter;

// A summary value as one CSV field: numbers as numbers, text as text, the rest as JSON.
std::string SummaryField(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null:
      return "";
    case nlohmann::json::value_t::string:
      return value.get<std::string>();
    case nlohmann::json::value_t::number_float:
      return store_detail::FormatDouble(value.get<double>());
    default:  // integers, booleans (true/false), arrays and objects
      return value.dump();
  }
}

void WriteCurves(const std::vector<TrialRecord>& trials, const std::string& path) {
  CsvWriter csv(path);
  for (const char* name :
       {"arm", "trial", "seed", "point", "episodes", "mean_score", "sd_score", "advice_used"})
    csv.Field(name);
  csv.EndRow();
  for (const TrialRecord& t : trials) {
    for (std::size_t i = 0; i < t.curve.size(); ++i) {
      const CurvePoint& p = t.curve[i];
      csv.Field(t.arm);
      csv.Field(std::to_string(t.trial));
      csv.Field(std::to_string(t.seed));
      csv.Field(std::to_string(i));
      csv.Field(std::to_string(p.episodes));
      csv.Field(p.mean_score);
      csv.Field(p.sd_score);
      csv.Field(std::to_string(p.advice_used));
      csv.EndRow();
    }
  }
  csv.Close();
}

void WriteEpisodes(const std::vector<TrialRecord>& trials, const std::string& path) {
  CsvWriter csv(path);
  for (const char* name : {"arm", "trial", "episode", "score", "length", "advice"}) csv.Field(name);
  csv.EndRow();
  for (const TrialRecord& t : trials) {
    for (const EpisodeRecord& e : t.episodes) {
      csv.Field(t.arm);
      csv.Field(std::to_string(t.trial));
      csv.Field(std::to_string(e.episode));
      csv.Field(e.score);
      csv.Field(std::to_string(e.length));
      csv.Field(std::to_string(e.advice));
      csv.EndRow();
    }
  }
  csv.Close();
}

void WriteTrials(const std::vector<TrialRecord>& trials, const std::string& path) {
  std::set<std::string> keys;  // sorted, so the columns do not depend on which trial has what
  for (const TrialRecord& t : trials)
    for (const auto& item : t.summary.items()) keys.insert(item.key());
  CsvWriter csv(path);
  for (const char* name : {"arm", "trial", "seed", "failed", "error", "seconds"}) csv.Field(name);
  for (const std::string& key : keys) csv.Field(key);
  csv.EndRow();
  for (const TrialRecord& t : trials) {
    csv.Field(t.arm);
    csv.Field(std::to_string(t.trial));
    csv.Field(std::to_string(t.seed));
    csv.Field(t.failed ? "true" : "false");
    csv.Field(t.error);
    csv.Field(t.seconds);
    for (const std::string& key : keys) {
      const auto it = t.summary.find(key);
      csv.Field(it == t.summary.end() ? std::string() : SummaryField(*it));
    }
    csv.EndRow();
  }
  csv.Close();
}

}  // namespace

void ExportCsv(const ResultStore& store, const std::string& dir) {
  namespace fs = std::filesystem;
  const std::vector<TrialRecord> trials = store.Load();
  const fs::path base(dir);
  const std::string curves = (base / "curves.csv").string(),
                    episodes = (base / "episodes.csv").string(),
                    trials_csv = (base / "trials.csv").string();
  // the store may sit in the folder under one of these names: never write over it
  for (const std::string& f : {curves, episodes, trials_csv})
    CheckNotSameFile(f, "CSV file", {{store.path(), "store"}});
  std::error_code ec;
  const bool existed = fs::exists(dir, ec);
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create directory: " + ec.message());
  // each file is written atomically (CsvWriter): a stop part-way leaves no file cut mid-row
  std::vector<std::string> written;
  try {
    WriteCurves(trials, curves);
    written.push_back(curves);
    WriteEpisodes(trials, episodes);
    written.push_back(episodes);
    WriteTrials(trials, trials_csv);
  } catch (const Error&) {
    // no partial export: remove the files this call wrote (only those) and the folder it made
    for (const std::string& f : written) fs::remove(f, ec);
    if (!existed) fs::remove(dir, ec);
    throw;
  }
}

}  // namespace ltt
