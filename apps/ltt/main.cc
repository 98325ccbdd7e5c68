// ltt: learning to teach. One executable, one subcommand per job.
#include <iostream>

#include "commands.h"
#include "ltt/core/error.h"

namespace ltt::cli {
int& ExitCode() {
  static int code = 0;
  return code;
}
}  // namespace ltt::cli

int main(int argc, char** argv) {
  CLI::App app{"ltt - reinforcement-learning teachers advising students under a budget"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "ltt 0.1.0");
  ltt::cli::AddSimulate(app);
  ltt::cli::AddTrain(app);
  ltt::cli::AddEvaluate(app);
  ltt::cli::AddWatch(app);
  ltt::cli::AddTeach(app);
  ltt::cli::AddTrainTeacher(app);
  ltt::cli::AddGaps(app);
  ltt::cli::AddRun(app);
  ltt::cli::AddReport(app);
  ltt::cli::AddStats(app);
  ltt::cli::AddExport(app);
  ltt::cli::AddMerge(app);
  ltt::cli::AddInspect(app);
  ltt::cli::AddReplay(app);
  ltt::cli::AddBench(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const ltt::Error& e) {
    std::cerr << "ltt: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "ltt: internal error: " << e.what() << "\n";
    return 3;
  }
  return ltt::cli::ExitCode();
}
