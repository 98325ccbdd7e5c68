// The examples' checks: each failed one prints what was expected and counts, and main
// returns non-zero when any failed, so ctest reports the example as failed.
#pragma once

#include <iostream>
#include <string>

namespace ltt::examples {

class Checks {
 public:
  void Expect(bool ok, const std::string& what) {
    std::cout << (ok ? "  ok    " : "  FAIL  ") << what << "\n";
    if (!ok) ++failed_;
  }
  // The exit status of the example.
  int Status() const {
    std::cout << (failed_ == 0 ? "all checks passed" : std::to_string(failed_) + " check(s) failed")
              << "\n";
    return failed_ == 0 ? 0 : 1;
  }

 private:
  int failed_ = 0;
};

}  // namespace ltt::examples
