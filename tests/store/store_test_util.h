// Shared pieces of the store tests: a scratch folder per test, sample records, raw file
// access, and a check that a call throws ltt::Error with given words in its message.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <initializer_list>
#include <string>

#include "ltt/store/records.h"
#include "temp_dir.h"

namespace ltt::testing {

Manifest SampleManifest(const std::string& config_hash = "abc123");
// A trial with a few curve points, episodes and summary entries, all derived from its key.
TrialRecord SampleTrial(const std::string& arm, int trial, std::uint64_t seed = 7);
TrialRecord FailedTrial(const std::string& arm, int trial, const std::string& error);

// Runs SQL on a store file directly, bypassing ResultStore (to corrupt it or look inside).
void RawExec(const std::string& path, const std::string& sql);
long RawCount(const std::string& path, const std::string& table);
std::string RawText(const std::string& path, const std::string& sql);

// Success when `f` throws ltt::Error whose message contains every one of `words`.
::testing::AssertionResult ThrowsErrorWith(const std::function<void()>& f,
                                           std::initializer_list<std::string> words);

}  // namespace ltt::testing
