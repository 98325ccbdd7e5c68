// Where the reference recordings are, if present. Tests that compare against them call
// LTT_REQUIRE_REFERENCE() first, so they skip cleanly on a checkout without shared/.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace ltt::testing {

// The reference folder, or an empty path when it is absent.
std::filesystem::path ReferenceDir();
// A file below the reference folder (which must exist: use after LTT_REQUIRE_REFERENCE).
std::string ReferenceFile(const std::string& relative);

}  // namespace ltt::testing

#define LTT_REQUIRE_REFERENCE()                                                     \
  do {                                                                              \
    if (::ltt::testing::ReferenceDir().empty())                                     \
      GTEST_SKIP() << "reference data not found (set LTT_REFERENCE_DIR to use it)"; \
  } while (false)
