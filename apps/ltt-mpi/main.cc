// ltt-mpi: `ltt run` across the ranks of an MPI job, for clusters:
//   mpirun -n K ltt-mpi run EXPERIMENT.toml [--scale NAME] [--store FILE] [key=value ...]
// Every rank parses the same command line; only rank 0 prints. The store it fills is the one
// `ltt run` would fill (up to trial times), and a run resumes the same way. No --shard: the
// ranks of one job already share the whole plan.
#include <fmt/core.h>
#include <mpi.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <sstream>

#include "ltt/core/error.h"
#include "ltt/run/mpi_runner.h"

namespace {

struct RunCliOptions {
  std::string experiment, scale, store;
  std::vector<std::string> overrides;
};

void RunRun(const RunCliOptions& o, int rank, int ranks) {
  const ltt::ExperimentConfig config =
      ltt::LoadExperimentOnAllRanks(MPI_COMM_WORLD, o.experiment, o.scale, o.overrides);
  ltt::RunOptions options;
  options.store_path = o.store;
  if (options.store_path.empty())
    options.store_path = config.name + (config.scale.empty() ? "" : "-" + config.scale) + ".db";
  options.ltt_version = LTT_VERSION;
  options.git_commit = LTT_GIT_COMMIT;
  const ltt::RunSummary s = ltt::RunExperimentMpi(MPI_COMM_WORLD, config, options);
  if (rank != 0) return;
  fmt::print(
      "{}: {} jobs planned, {} already stored, {} run ({} failed) in {:.1f} s on {} ranks -> {}\n",
      config.name, s.planned, s.skipped, s.ran, s.failed, s.seconds, ranks, options.store_path);
  for (const std::string& e : s.errors) fmt::print(stderr, "failed: {}\n", e);
  if (s.failed > 0)
    throw ltt::Error(fmt::format("{} of {} jobs failed (stored as failed; run again to retry them)",
                                 s.failed, s.ran));
}

int Main(int argc, char** argv, int rank, int ranks) {
  CLI::App app{"ltt-mpi - run an ltt experiment across the ranks of an MPI job"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "ltt-mpi " LTT_VERSION);
  auto o = std::make_shared<RunCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Run an experiment file into a results store (resumes), as ltt run");
  cmd->add_option("experiment", o->experiment, "Experiment file (TOML), readable by every rank")
      ->required();
  cmd->add_option("overrides", o->overrides,
                  "key=value overrides, e.g. experiment.trials=5 protocol.episodes=200");
  cmd->add_option("--scale", o->scale, "Apply the experiment's [scale.NAME] overrides");
  cmd->add_option("--store", o->store,
                  "Results store, written by rank 0 only (default: NAME[-SCALE].db)");
  cmd->callback([o, rank, ranks] { RunRun(*o, rank, ranks); });
  // every rank parses (they all need the options) but only rank 0 speaks
  std::ostringstream quiet;
  std::ostream& out = rank == 0 ? std::cout : quiet;
  std::ostream& err = rank == 0 ? std::cerr : quiet;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e, out, err);
  } catch (const ltt::Error& e) {  // thrown on every rank alike
    err << "ltt-mpi: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "ltt-mpi: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const int code = Main(argc, argv, rank, ranks);
  MPI_Finalize();
  return code;
}
