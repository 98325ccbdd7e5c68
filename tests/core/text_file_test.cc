#include "ltt/core/text_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "ltt/core/error.h"
#include "temp_dir.h"

namespace ltt {
namespace {

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(TextFileTest, TrimAndNumbers) {
  EXPECT_EQ(Trim(" \t a b \r"), "a b");
  EXPECT_EQ(Trim("   "), "");
  EXPECT_EQ(ParseFiniteNumber("f", 3, "w", "-1.5e2"), -150.0);
  EXPECT_EQ(ErrorOf([] { ParseFiniteNumber("f", 3, "w", "1.5x"); }),
            "f:3: w '1.5x' is not a number");
  EXPECT_EQ(ErrorOf([] { ParseFiniteNumber("f", 3, "w", "nan"); }), "f:3: w 'nan' is not finite");
  EXPECT_EQ(ErrorOf([] { ParseFiniteNumber("f", 3, "w", "1e999"); }),
            "f:3: w '1e999' is not a number");
  EXPECT_EQ(ParseFiniteNumber("f", 1, "w", ExactNumber(1.0 / 3.0)), 1.0 / 3.0);
}

TEST(TextFileTest, AtomicWriteAndRead) {
  const auto dir = std::filesystem::temp_directory_path() / "ltt_text_file_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "a.txt").string();
  WriteTextFileAtomically(path, "hello\n", "test file");
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  EXPECT_EQ(ReadTextFile(path, "test file"), "hello\n");
  const std::string missing = (dir / "no" / "b.txt").string();
  EXPECT_EQ(ErrorOf([&] { WriteTextFileAtomically(missing, "x", "test file"); }),
            missing + ": cannot write test file (is the folder there and writable?)");
  EXPECT_EQ(ErrorOf([&] { ReadTextFile(missing, "test file"); }),
            missing + ": cannot open test file");
  std::filesystem::remove_all(dir);
}

TEST(TextFileTest, CheckWritableProbesAndCleansUp) {
  const testing::TempDir dir;
  const std::string ok = dir.File("out.policy");
  CheckWritable(ok, "policy file");
  EXPECT_FALSE(std::filesystem::exists(ok));  // nothing is left: not the file, not the probe
  EXPECT_FALSE(std::filesystem::exists(ok + ".probe"));
  const std::string missing = dir.File("no/out.policy");
  EXPECT_EQ(ErrorOf([&] { CheckWritable(missing, "policy file"); }),
            missing + ": cannot write policy file here (is the folder there and writable?)");
  EXPECT_FALSE(std::filesystem::exists(dir.File("no")));
}

}  // namespace
}  // namespace ltt
