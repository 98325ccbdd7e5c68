#include "ltt/core/check.h"

namespace ltt::detail {

void FailCheck(const char* file, int line, const std::string& message) {
  throw Error(std::string(file) + ":" + std::to_string(line) + ": check failed: " + message);
}

}  // namespace ltt::detail
