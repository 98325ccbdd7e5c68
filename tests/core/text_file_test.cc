#include "ltt/core/text_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <functional>

#include "ltt/core/error.h"
#include "ltt/core/toml_keys.h"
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
            "f:3: w '1.5x' is not a number (expected a decimal number (such as 5, -0.25 or "
            "1e-4))");
  EXPECT_EQ(ErrorOf([] { ParseFiniteNumber("f", 3, "w", "nan"); }), "f:3: w 'nan' is not finite");
  EXPECT_EQ(ErrorOf([] { ParseFiniteNumber("f", 3, "w", "1e999"); }),
            "f:3: w '1e999' is out of range (too large or too small for a double)");
  EXPECT_NE(ErrorOf([] { ParseFiniteNumber("f", 3, "w", "0x1p3"); }).find("is not a number"),
            std::string::npos);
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

// A whole-file read stops past its bound: /dev/zero once filled the memory.
TEST(TextFileTest, ReadsAreBounded) {
  EXPECT_EQ(ErrorOf([] { ReadTextFile("/dev/zero", "policy file"); }),
            "/dev/zero: the policy file is larger than 16 MiB (is it the right file?)");
  EXPECT_EQ(ErrorOf([] { ReadTextFile("/dev/zero", "maze file", 1000); }),
            "/dev/zero: the maze file is larger than 1000 bytes (is it the right file?)");
  const auto dir = std::filesystem::temp_directory_path() / "ltt_text_file_bounded";
  std::filesystem::create_directories(dir);
  EXPECT_EQ(ErrorOf([&] { ReadTextFile(dir.string(), "policy file"); }),
            dir.string() + ": cannot open policy file: it is a directory");
  const std::string path = (dir / "exact.txt").string();
  WriteTextFileAtomically(path, std::string(1000, 'x'), "test file");
  EXPECT_EQ(ReadTextFile(path, "test file", 1000).size(), 1000u);
  std::filesystem::remove_all(dir);
}

TEST(TextFileTest, LongValuesAreShortenedInErrors) {
  EXPECT_EQ(Shorten("abc"), "abc");
  EXPECT_EQ(Shorten(std::string(40, '9')), std::string(40, '9'));
  EXPECT_EQ(Shorten(std::string(300, '9')), std::string(40, '9') + "…");
  EXPECT_EQ(ErrorOf([] { ParseFiniteNumber("f", 3, "w", std::string(300, '1') + "x"); }),
            "f:3: w '" + std::string(40, '1') +
                "…' is not a number (expected a decimal number "
                "(such as 5, -0.25 or 1e-4))");
}

TEST(TextFileTest, DeepTomlKeysAreRefusedNamingTheLine) {
  std::string deep = "a";
  for (int i = 1; i < 64; ++i) deep += ".a";  // 64 parts: allowed
  EXPECT_NO_THROW(CheckTomlKeyDepth(deep + " = 1.5\n", "t"));
  EXPECT_EQ(ErrorOf([&] { CheckTomlKeyDepth("x = \"\"\"\n\n\"\"\"\n" + deep + ".a = 1\n", "t"); }),
            "t:4: a key with more than 64 parts (a dotted key or [table] header; ltt's keys "
            "have at most 3)");
  // strings, literal strings and comments hold no keys
  EXPECT_NO_THROW(CheckTomlKeyDepth("x = '" + deep + ".a'\n# " + deep + ".a\n", "t"));
  EXPECT_NO_THROW(CheckTomlKeyDepth("x = [1.5, 2.5, {a.b = 3}]\n", "t"));
}

// One file by any name: a hard link, a symbolic link and "./x" are x; two new names are one
// when they name one place.
TEST(TextFileTest, SameFileComparesDeviceAndInodeNotNames) {
  testing::TempDir tmp;
  const std::string a = tmp.File("a.txt");
  WriteTextFileAtomically(a, "text\n", "file");
  std::filesystem::create_hard_link(a, tmp.File("hard.txt"));
  std::filesystem::create_symlink(a, tmp.File("soft.txt"));
  WriteTextFileAtomically(tmp.File("b.txt"), "text\n", "file");
  EXPECT_TRUE(SameFile(a, tmp.File("hard.txt")));
  EXPECT_TRUE(SameFile(a, tmp.File("soft.txt")));
  EXPECT_TRUE(SameFile(a, (tmp.path() / "." / "a.txt").string()));
  EXPECT_FALSE(SameFile(a, tmp.File("b.txt")));
  EXPECT_TRUE(SameFile(tmp.File("new.txt"), (tmp.path() / "x" / ".." / "new.txt").string()));
  EXPECT_FALSE(SameFile(tmp.File("new.txt"), tmp.File("other.txt")));
  EXPECT_FALSE(SameFile(tmp.File("new.txt"), a));
  EXPECT_EQ(ErrorOf([&] {
              CheckNotSameFile(tmp.File("hard.txt"), "curve file",
                               {{tmp.File("b.txt"), "policy file"}, {a, "acting policy"}});
            }),
            tmp.File("hard.txt") + ": cannot write curve file: it is the same file as the acting " +
                "policy " + a);
  EXPECT_EQ(ErrorOf([&] {
              CheckNotSameFile(tmp.File("new.txt"), "x", {{a, "input"}});
            }),
            "no error");
}

// Opening a FIFO for reading waits for a writer: a FIFO given as an input hung the command.
TEST(TextFileTest, InputsThatAreNotRegularFilesAreRefusedOrReadWithoutWaiting) {
  testing::TempDir tmp;
  const std::string fifo = tmp.File("in.fifo");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0644), 0);
  EXPECT_EQ(ErrorOf([&] { CheckRegularInput(fifo, "store"); }),
            fifo + ": cannot read store: it is a FIFO (expected a regular file)");
  EXPECT_EQ(
      ErrorOf([&] { CheckRegularInput(tmp.path().string(), "store"); }),
      tmp.path().string() + ": cannot read store: it is a directory (expected a regular file)");
  std::filesystem::create_symlink(tmp.File("nowhere"), tmp.File("dangling"));
  EXPECT_NE(ErrorOf([&] {
              CheckRegularInput(tmp.File("dangling"), "store");
            }).find("a symbolic link to nothing"),
            std::string::npos);
  EXPECT_EQ(ErrorOf([&] { CheckRegularInput(tmp.File("missing"), "store"); }), "no error");
  EXPECT_EQ(ReadTextFile(fifo, "policy file"), "") << "no writer: read as empty, not waited for";
}

}  // namespace
}  // namespace ltt
