// ltt: learning to teach. One executable, one subcommand per job.
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "commands.h"
#include "ltt/core/error.h"
#include "usage_errors.h"

namespace ltt::cli {
int& ExitCode() {
  static int code = 0;
  return code;
}
}  // namespace ltt::cli

namespace {

// Output cut short (a full disk, /dev/full, a file-size limit) is an error, not a success:
// stdout is flushed and checked once, after the command ran.
bool StdoutFailed(std::string& reason) {
  errno = 0;
  std::cout.flush();
  const bool failed = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout) != 0;
  reason = errno != 0 ? std::strerror(errno) : "write error";
  return failed;
}

int StdoutError(const std::string& reason) {
  std::cerr << "ltt: error: cannot write the output to stdout: " << reason << "\n";
  return ltt::cli::kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  // past a file-size limit (ulimit -f) a write fails with EFBIG, reported like any other write
  // error, instead of the signal killing ltt mid-file
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"ltt - reinforcement-learning teachers advising students under a budget"};
  app.require_subcommand(1);
  // the commit is the one the build was configured at (a later build of a newer checkout
  // without reconfiguring keeps it)
  app.set_version_flag("--version", "ltt " LTT_VERSION " (commit " LTT_GIT_COMMIT ")");
  ltt::cli::AddSimulate(app);
  ltt::cli::AddTrain(app);
  ltt::cli::AddEvaluate(app);
  ltt::cli::AddWatch(app);
  ltt::cli::AddTeach(app);
  ltt::cli::AddTrainTeacher(app);
  ltt::cli::AddGaps(app);
  ltt::cli::AddOptimalTeacher(app);
  ltt::cli::AddTeachingTask(app);
  ltt::cli::AddRun(app);
  ltt::cli::AddReport(app);
  ltt::cli::AddPlot(app);
  ltt::cli::AddStats(app);
  ltt::cli::AddExport(app);
  ltt::cli::AddMerge(app);
  ltt::cli::AddInspect(app);
  ltt::cli::AddReplay(app);
  ltt::cli::AddBench(app);
  ltt::cli::AddList(app);
  ltt::cli::AddPlaythrough(app);
#ifdef LTT_WITH_PLAY
  ltt::cli::AddPlay(app);
#endif
  ltt::cli::RequireStrictNumbers(app);
  // CLI11 would say only "A subcommand is required" for a mistyped command
  if (const auto unknown = ltt::cli::UnknownCommandMessage(app, argc, argv))
    return ltt::cli::ReportUsage(*unknown);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = ltt::cli::ReportParseError(app, e);
    if (std::string reason; code == 0 && StdoutFailed(reason)) return StdoutError(reason);
    return code;
  } catch (const ltt::Error& e) {
    std::cerr << "ltt: error: " << ltt::cli::Readable(e.what()) << "\n";
    return ltt::cli::kExitBadInput;
  } catch (const std::exception& e) {
    // fmt::print throws when stdout cannot take its text
    if (std::string reason; StdoutFailed(reason)) return StdoutError(reason);
    std::cerr << "ltt: internal error: " << e.what() << "\n";
    return ltt::cli::kExitInternal;
  }
  if (std::string reason; StdoutFailed(reason)) return StdoutError(reason);
  return ltt::cli::ExitCode();
}
