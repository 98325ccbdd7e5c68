#include "ltt/core/text_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>

#include "ltt/core/error.h"
#include "ltt/core/number.h"

namespace ltt {

void FailAt(const std::string& source, int line, const std::string& what) {
  throw Error(source + ":" + std::to_string(line) + ": " + what);
}

std::string Trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

double ParseFiniteNumber(const std::string& source, int line, const std::string& what,
                         const std::string& text) {
  if (const auto v = ParseStrictNumber(text)) return *v;
  FailAt(source, line, what + " '" + Shorten(text) + "' " + StrictNumberProblem(text));
}

double ParseWeight(const std::string& source, int line, const std::string& what,
                   const std::string& text) {
  const double v = ParseFiniteNumber(source, line, what, text);
  if (std::fabs(v) > kMaxWeightMagnitude)
    FailAt(source, line,
           what + " '" + Shorten(text) +
               "' is out of range: expected a magnitude of at most 1e100 (larger ones "
               "overflow the Q-values)");
  return v;
}

std::string ExactNumber(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string SizeText(std::size_t bytes) {
  if (bytes >= (std::size_t{1} << 20) && bytes % (std::size_t{1} << 20) == 0)
    return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= (std::size_t{1} << 10) && bytes % (std::size_t{1} << 10) == 0)
    return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

std::string ReadTextFile(const std::string& path, const std::string& what, std::size_t max_bytes) {
  // without waiting: opening a FIFO nobody writes to would block forever (it reads as empty)
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) throw Error(path + ": cannot open " + what);
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  if (const int flags = ::fcntl(fd, F_GETFL); flags >= 0)
    static_cast<void>(::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK));
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode))
    throw Error(path + ": cannot open " + what + ": it is a directory");
  std::string text;
  char buffer[1 << 16];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw Error(path + ": cannot read " + what + ": " + std::strerror(errno));
    if (n == 0) break;
    if (text.size() + static_cast<std::size_t>(n) > max_bytes)
      throw Error(path + ": the " + what + " is larger than " + SizeText(max_bytes) +
                  " (is it the right file?)");
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}

namespace {

std::string KindOfMode(mode_t mode) {
  switch (mode & S_IFMT) {
    case S_IFREG:
      return "";
    case S_IFDIR:
      return "a directory";
    case S_IFLNK:
      return "a symbolic link";
    case S_IFIFO:
      return "a FIFO";
    case S_IFCHR:
      return "a character device";
    case S_IFBLK:
      return "a block device";
    case S_IFSOCK:
      return "a socket";
    default:
      return "not a regular file";
  }
}

// The path's directory made absolute and free of symbolic links, with its last part: where a
// file that does not exist yet would be.
std::string Place(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(path, ec).lexically_normal();
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(absolute, ec);
  return ec ? absolute.string() : canonical.string();
}

bool Exists(const std::string& path) {
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0 || errno != ENOENT;
}

// CreateUniqueBeside, keeping the new file open for writing: its descriptor in `fd`.
std::string CreateUniqueOpen(const std::string& path, const std::string& what,
                             const std::vector<std::string>& also_free, int& fd) {
  static constexpr char kLetters[] =
      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  std::random_device device;
  std::mt19937_64 rng((std::uint64_t{device()} << 32) ^ device() ^
                      static_cast<std::uint64_t>(::getpid()));
  std::uniform_int_distribution<std::size_t> pick(0, sizeof kLetters - 2);
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string name = path + ".tmp-";
    for (int i = 0; i < 8; ++i) name += kLetters[pick(rng)];
    bool taken = false;
    for (const std::string& suffix : also_free) taken = taken || Exists(name + suffix);
    if (taken) continue;
    fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) return name;
    if (errno != EEXIST) break;
  }
  throw Error(path + ": cannot write " + what + " (is the folder there and writable?)");
}

}  // namespace

std::string KindOf(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return "";
  return KindOfMode(st.st_mode);
}

void CheckRegularInput(const std::string& path, const std::string& what) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return;
  if (S_ISLNK(st.st_mode) && ::stat(path.c_str(), &st) != 0)
    throw Error(path + ": cannot read " + what +
                ": it is a symbolic link to nothing (expected a regular file)");
  if (!S_ISREG(st.st_mode))
    throw Error(path + ": cannot read " + what + ": it is " + KindOfMode(st.st_mode) +
                " (expected a regular file)");
}

bool SameFile(const std::string& a, const std::string& b) {
  struct stat sa {};
  struct stat sb {};
  const bool a_exists = ::stat(a.c_str(), &sa) == 0;
  const bool b_exists = ::stat(b.c_str(), &sb) == 0;
  if (a_exists && b_exists) return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  if (a_exists || b_exists) return false;
  return Place(a) == Place(b);
}

void CheckNotSameFile(const std::string& output, const std::string& what,
                      const std::vector<NamedFile>& others) {
  for (const NamedFile& other : others)
    if (SameFile(output, other.path))
      throw Error(output + ": cannot write " + what + ": it is the same file as the " + other.role +
                  " " + other.path);
}

void CheckReplaceable(const std::string& path, const std::string& what) {
  const std::string kind = KindOf(path);
  if (!kind.empty())
    throw Error(path + ": cannot write " + what + ": it is " + kind +
                " (only a regular file or a new name is written)");
}

std::string CreateUniqueBeside(const std::string& path, const std::string& what,
                               const std::vector<std::string>& also_free) {
  int fd = -1;
  std::string name = CreateUniqueOpen(path, what, also_free, fd);
  ::close(fd);
  return name;
}

void CheckWritable(const std::string& path, const std::string& what) {
  CheckReplaceable(path, what);
  std::string probe;
  try {
    probe = CreateUniqueBeside(path, what);
  } catch (const Error&) {
    throw Error(path + ": cannot write " + what + " here (is the folder there and writable?)");
  }
  ::unlink(probe.c_str());
}

AtomicFile::AtomicFile(std::string path, std::string what)
    : path_(std::move(path)), what_(std::move(what)) {
  CheckReplaceable(path_, what_);
  tmp_ = CreateUniqueOpen(path_, what_, {}, fd_);
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !tmp_.empty()) ::unlink(tmp_.c_str());
}

void AtomicFile::Fail(const std::string& what_failed, int error) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!tmp_.empty()) ::unlink(tmp_.c_str());
  tmp_.clear();
  throw Error(path_ + ": " + what_failed + ": " + std::strerror(error));
}

void AtomicFile::Write(std::string_view bytes) {
  if (fd_ < 0) throw Error(path_ + ": the " + what_ + " was already closed");
  buffer_.append(bytes);
  if (buffer_.size() >= 1 << 16) Flush();
}

void AtomicFile::Flush() {
  std::size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) Fail("writing the " + what_ + " failed", n < 0 ? errno : EIO);
    done += static_cast<std::size_t>(n);
  }
  buffer_.clear();
}

void AtomicFile::Commit() {
  if (fd_ < 0) throw Error(path_ + ": the " + what_ + " was already closed");
  Flush();
  if (::fsync(fd_) != 0 && errno != EINVAL) Fail("writing the " + what_ + " failed", errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) Fail("writing the " + what_ + " failed", errno);
  // checked again: something may have appeared at the path while the file was written
  CheckReplaceable(path_, what_);
  if (::rename(tmp_.c_str(), path_.c_str()) != 0)
    Fail("cannot write " + what_ + ": renaming " + tmp_ + " failed", errno);
  committed_ = true;
}

void WriteTextFileAtomically(const std::string& path, const std::string& text,
                             const std::string& what) {
  AtomicFile file(path, what);
  file.Write(text);
  file.Commit();
}

}  // namespace ltt
