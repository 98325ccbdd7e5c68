// The figure script (scripts/plot_report.py, compiled into ltt) and how it is run: `ltt report`
// and `ltt plot` both write it beside their data and run it with python3, without a shell.
#pragma once

#include <string>
#include <vector>

namespace ltt::report {

// The text of scripts/plot_report.py as it was when ltt was configured: being compiled in, it
// is found the same way from the build tree and after `cmake --install`.
const char* PlotScriptText();

// How running the figure script went.
struct FigureRun {
  enum class Outcome { kDone, kUnavailable, kFailed } outcome = Outcome::kDone;
  std::string detail;                // for kUnavailable and kFailed
  std::vector<std::string> written;  // the files the script says it wrote, one per line
};

// Runs `python script ARGS...` from an argument vector (no shell: any character in a path or
// argument is just a character), stdout and stderr into `log`, and waits for it. kUnavailable:
// python cannot be run or has no matplotlib; kFailed: the script failed otherwise.
FigureRun RunFigureScript(const std::string& python, const std::string& script,
                          const std::vector<std::string>& args, const std::string& log);

}  // namespace ltt::report
