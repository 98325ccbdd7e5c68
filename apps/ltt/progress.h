// A progress bar with ETA on stderr, shown only when stderr is a terminal.
#pragma once

#include <chrono>
#include <string>

namespace ltt::cli {

class Progress {
 public:
  Progress(std::string label, long total);
  ~Progress();
  void Update(long done);

 private:
  std::string label_;
  long total_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace ltt::cli
