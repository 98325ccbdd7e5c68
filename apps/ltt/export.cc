// ltt export: a result store as tidy CSV files, for analysis outside ltt.
#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <string>

#include "commands.h"
#include "ltt/store/export_csv.h"
#include "ltt/store/result_store.h"

namespace ltt::cli {
namespace {

struct ExportOptions {
  std::string store;
  std::string csv_dir;
};

void RunExport(const ExportOptions& o) {
  const ResultStore store = ResultStore::OpenReadOnly(o.store);
  ExportCsv(store, o.csv_dir);
  for (const char* name : {"trials.csv", "curves.csv", "episodes.csv"}) {
    fmt::print("{}\n", (std::filesystem::path(o.csv_dir) / name).string());
  }
}

}  // namespace

void AddExport(CLI::App& app) {
  auto opts = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand("export", "Export a result store as CSV files, read-only");
  cmd->add_option("store", opts->store, "Result store file")->required();
  cmd->add_option("--csv", opts->csv_dir, "Folder for trials.csv, curves.csv, episodes.csv")
      ->required();
  cmd->callback([opts] { RunExport(*opts); });
}

}  // namespace ltt::cli
