#include "report/figure_script.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>

#include "ltt/core/error.h"
#include "ltt/core/text_file.h"

namespace ltt {
extern const char* const kPlotScript;  // generated from scripts/plot_report.py
}  // namespace ltt

namespace ltt::report {

const char* PlotScriptText() { return kPlotScript; }

namespace {

FigureRun RunInto(const std::string& python, const std::string& script,
                  const std::vector<std::string>& script_args, const std::string& log);

// The log is written like every other file: into a new temporary beside it, renamed over it
// when the script has ended (never through a symbolic link or into a FIFO).
class LogFile {
 public:
  explicit LogFile(std::string path)
      : path_(std::move(path)), tmp_(CreateUniqueBeside(path_, "figure log")) {
    CheckReplaceable(path_, "figure log");
  }
  ~LogFile() {
    if (!tmp_.empty()) ::unlink(tmp_.c_str());
  }
  LogFile(const LogFile&) = delete;
  LogFile& operator=(const LogFile&) = delete;
  const std::string& temporary() const { return tmp_; }
  void Commit() {
    CheckReplaceable(path_, "figure log");
    if (::rename(tmp_.c_str(), path_.c_str()) != 0)
      throw Error(path_ + ": cannot write figure log: " + std::strerror(errno));
    tmp_.clear();
  }

 private:
  std::string path_, tmp_;
};

}  // namespace

FigureRun RunFigureScript(const std::string& python, const std::string& script,
                          const std::vector<std::string>& script_args, const std::string& log) {
  LogFile log_file(log);
  FigureRun run = RunInto(python, script, script_args, log_file.temporary());
  log_file.Commit();
  return run;
}

namespace {

FigureRun RunInto(const std::string& python, const std::string& script,
                  const std::vector<std::string>& script_args, const std::string& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_TRUNC | O_NOFOLLOW, 0);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<std::string> args = {python, script};
  args.insert(args.end(), script_args.begin(), script_args.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = ::posix_spawnp(&pid, python.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  FigureRun run;
  if (rc == ENOENT || rc == EACCES || rc == ENOEXEC) {
    run.outcome = FigureRun::Outcome::kUnavailable;
    run.detail = python + " cannot be run (" + std::strerror(rc) + ")";
    return run;
  }
  if (rc != 0) {
    run.outcome = FigureRun::Outcome::kFailed;
    run.detail = "cannot start " + python + ": " + std::strerror(rc);
    return run;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) {
      run.outcome = FigureRun::Outcome::kFailed;
      run.detail = std::string("cannot wait for the figure script: ") + std::strerror(errno);
      return run;
    }
  const std::string text = [&] {
    std::ifstream in(log);
    std::ostringstream all;
    all << in.rdbuf();
    return all.str();
  }();
  // the script prints each file it wrote on a line of its own (and its errors elsewhere)
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    for (const char* ext : {".png", ".pdf", ".svg"})
      if (line.size() > 4 && line.compare(line.size() - 4, 4, ext) == 0)
        run.written.push_back(line);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return run;
  // the script's own message and exit code when matplotlib is missing (scripts/plot_report.py)
  if (WIFEXITED(status) && WEXITSTATUS(status) == 1 &&
      text.find("matplotlib is not available") != std::string::npos) {
    run.outcome = FigureRun::Outcome::kUnavailable;
    run.detail = python + " has no matplotlib";
    return run;
  }
  run.outcome = FigureRun::Outcome::kFailed;
  // a refused output or a folder it cannot write: the script says which, on a line of its own
  constexpr std::string_view kError = "plot_report.py: error: ";
  std::istringstream again(text);
  for (std::string line; std::getline(again, line);)
    if (line.starts_with(kError)) {
      run.detail = line.substr(kError.size());
      return run;
    }
  run.detail = WIFEXITED(status)
                   ? python + " exited with status " + std::to_string(WEXITSTATUS(status))
                   : python + " was killed by signal " + std::to_string(WTERMSIG(status));
  return run;
}

}  // namespace

}  // namespace ltt::report
