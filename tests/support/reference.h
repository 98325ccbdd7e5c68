// Where the reference recordings are. They ship with the project (tests/data/reference), so
// the comparison tests run in every clone. The reference framework's own files are not
// shipped: tests that need them call LTT_REQUIRE_FRAMEWORK() first and skip without them.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace ltt::testing {

// The recordings' folder: LTT_REFERENCE_DIR when set, else the project's own copy.
std::filesystem::path ReferenceDir();
// A file below the recordings' folder.
std::string ReferenceFile(const std::string& relative);

// The reference framework's own files (its maze file), or an empty path when absent.
std::filesystem::path FrameworkDir();
// A file below the framework's folder (use after LTT_REQUIRE_FRAMEWORK).
std::string FrameworkFile(const std::string& relative);

}  // namespace ltt::testing

#define LTT_REQUIRE_FRAMEWORK()                                                               \
  do {                                                                                        \
    if (::ltt::testing::FrameworkDir().empty())                                               \
      GTEST_SKIP() << "the reference framework's files are not here (set LTT_FRAMEWORK_DIR)"; \
  } while (false)
