// Each subcommand registers itself on the root CLI11 app and returns its exit code
// through the `run` callback it installs.
#pragma once

#include <CLI/CLI.hpp>

namespace ltt::cli {

// The exit code a subcommand's callback leaves for main() (0 unless it says otherwise).
int& ExitCode();

void AddSimulate(CLI::App& app);
void AddInspect(CLI::App& app);
void AddReplay(CLI::App& app);
void AddBench(CLI::App& app);
void AddTrain(CLI::App& app);
void AddEvaluate(CLI::App& app);
void AddWatch(CLI::App& app);
void AddTeach(CLI::App& app);
void AddGaps(CLI::App& app);
void AddTrainTeacher(CLI::App& app);
void AddOptimalTeacher(CLI::App& app);
void AddTeachingTask(CLI::App& app);
void AddRun(CLI::App& app);
void AddReport(CLI::App& app);
void AddPlot(CLI::App& app);
void AddStats(CLI::App& app);
void AddExport(CLI::App& app);
void AddMerge(CLI::App& app);
void AddList(CLI::App& app);
void AddPlaythrough(CLI::App& app);
void AddPlay(CLI::App& app);

}  // namespace ltt::cli
