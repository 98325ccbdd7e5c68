// EXPECT_TRUE(ThrowsErrorWith([&] { ... }, "fragment")): the call must throw ltt::Error
// whose message contains the fragment. The suites link gtest without gmock, so this stands
// in for gmock's ThrowsMessage(HasSubstr(...)).
#pragma once

#include <gtest/gtest.h>

#include <exception>
#include <string>
#include <string_view>

#include "ltt/core/error.h"

namespace ltt {

template <typename F>
::testing::AssertionResult ThrowsErrorWith(F&& call, std::string_view fragment) {
  try {
    call();
  } catch (const Error& e) {
    const std::string what = e.what();
    if (what.find(fragment) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << "ltt::Error \"" << what << "\" does not contain \"" << fragment << "\"";
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "threw a non-ltt exception: " << e.what();
  }
  return ::testing::AssertionFailure() << "nothing was thrown; expected \"" << fragment << "\"";
}

}  // namespace ltt
