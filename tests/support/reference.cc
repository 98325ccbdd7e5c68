#include "reference.h"

#include <cstdlib>

namespace ltt::testing {

std::filesystem::path ReferenceDir() {
  // an environment override first, then the folder configured at build time
  std::filesystem::path dir;
  if (const char* env = std::getenv("LTT_REFERENCE_DIR"); env && *env)
    dir = env;
  else
    dir = LTT_REFERENCE_DIR_DEFAULT;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return {};
  return dir;
}

std::string ReferenceFile(const std::string& relative) {
  return (ReferenceDir() / relative).string();
}

}  // namespace ltt::testing
