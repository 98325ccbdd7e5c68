#include "reference.h"

#include <cstdlib>

namespace ltt::testing {
namespace {

// an environment override first, then the folder configured at build time
std::filesystem::path Configured(const char* variable, const char* fallback) {
  if (const char* env = std::getenv(variable); env && *env) return env;
  return fallback;
}

}  // namespace

std::filesystem::path ReferenceDir() {
  return Configured("LTT_REFERENCE_DIR", LTT_REFERENCE_DIR_DEFAULT);
}

std::string ReferenceFile(const std::string& relative) {
  return (ReferenceDir() / relative).string();
}

std::filesystem::path FrameworkDir() {
  const std::filesystem::path dir = Configured("LTT_FRAMEWORK_DIR", LTT_FRAMEWORK_DIR_DEFAULT);
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return {};
  return dir;
}

std::string FrameworkFile(const std::string& relative) {
  return (FrameworkDir() / relative).string();
}

}  // namespace ltt::testing
