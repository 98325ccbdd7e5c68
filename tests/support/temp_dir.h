// Scratch files for tests: a fresh folder per test, and whole-file reads and writes.
#pragma once

#include <filesystem>
#include <string>

namespace ltt::testing {

// A fresh folder under the system temp folder, named after the running test, removed with
// everything in it at the end.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string File(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

std::string ReadBytes(const std::string& path);
void WriteBytes(const std::string& path, const std::string& bytes);

}  // namespace ltt::testing
