#include "ltt/core/text_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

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

// The atomic writer replaces only a regular file or writes a new name: a FIFO or a symbolic
// link (or a device: not tried here, where an old writer would rename over /dev/null) is refused
// with one error naming the path and what it is, and left as it was.
TEST(TextFileTest, OnlyARegularFileIsReplaced) {
  const testing::TempDir dir;
  const std::string fifo = dir.File("out.fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(ErrorOf([&] { WriteTextFileAtomically(fifo, "x", "policy file"); }),
            fifo +
                ": cannot write policy file: it is a FIFO (only a regular file or a new name "
                "is written)");
  EXPECT_EQ(ErrorOf([&] { CheckWritable(fifo, "policy file"); }),
            fifo +
                ": cannot write policy file: it is a FIFO (only a regular file or a new name "
                "is written)");
  EXPECT_TRUE(std::filesystem::is_fifo(fifo));
  const std::string target = dir.File("target.txt"), link = dir.File("link.txt");
  WriteTextFileAtomically(target, "kept\n", "test file");
  std::filesystem::create_symlink(target, link);
  EXPECT_EQ(ErrorOf([&] { WriteTextFileAtomically(link, "x", "test file"); }),
            link +
                ": cannot write test file: it is a symbolic link (only a regular file or a new "
                "name is written)");
  EXPECT_TRUE(std::filesystem::is_symlink(link));
  EXPECT_EQ(ReadTextFile(target, "test file"), "kept\n");
  WriteTextFileAtomically(target, "new\n", "test file");  // a regular file is replaced
  EXPECT_EQ(ReadTextFile(target, "test file"), "new\n");
}

// Files that happen to have the names of the writer's temporaries are never touched: the
// temporaries and probes have unique names, created exclusively.
TEST(TextFileTest, FilesNamedLikeTemporariesAreKept) {
  const testing::TempDir dir;
  const std::string path = dir.File("out.policy");
  WriteTextFileAtomically(path + ".tmp", "notes\n", "test file");
  WriteTextFileAtomically(path + ".probe", "notes\n", "test file");
  CheckWritable(path, "policy file");
  WriteTextFileAtomically(path, "policy\n", "policy file");
  EXPECT_EQ(ReadTextFile(path + ".tmp", "test file"), "notes\n");
  EXPECT_EQ(ReadTextFile(path + ".probe", "test file"), "notes\n");
  EXPECT_EQ(ReadTextFile(path, "policy file"), "policy\n");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 3);
}

// An unfinished AtomicFile leaves the old file and no temporary.
TEST(TextFileTest, AnUnfinishedAtomicFileLeavesTheOldFile) {
  const testing::TempDir dir;
  const std::string path = dir.File("a.csv");
  WriteTextFileAtomically(path, "old\n", "test file");
  std::string temporary;
  {
    AtomicFile file(path, "test file");
    file.Write("half a ro");
    temporary = file.temporary();
    EXPECT_TRUE(std::filesystem::exists(temporary));
  }
  EXPECT_FALSE(std::filesystem::exists(temporary));
  EXPECT_EQ(ReadTextFile(path, "test file"), "old\n");
}

}  // namespace
}  // namespace ltt
