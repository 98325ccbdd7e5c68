#include "ltt/store/store_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include "ltt/core/error.h"

namespace ltt::store_detail {
namespace {

// The pid of the process holding an flock on the file (from /proc/locks, where the kernel
// lists every lock with its file's device and inode), or "" when it cannot be told.
std::string HolderOf(const struct stat& file) {
  std::ifstream locks("/proc/locks");
  std::string fallback;
  for (std::string line; std::getline(locks, line);) {
    // "1: FLOCK  ADVISORY  WRITE 4242 08:01:131090 0 EOF"; waiters have "->" after the number
    std::istringstream in(line);
    std::string number, type, advisory, mode, pid, id;
    if (!(in >> number >> type) || type != "FLOCK" || !(in >> advisory >> mode >> pid >> id))
      continue;
    unsigned major = 0, minor = 0;
    unsigned long long inode = 0;
    if (std::sscanf(id.c_str(), "%x:%x:%llu", &major, &minor, &inode) != 3) continue;
    if (inode != static_cast<unsigned long long>(file.st_ino)) continue;
    // an overlay file system shows the inode of the file beneath, on another device
    if (major == ::major(file.st_dev) && minor == ::minor(file.st_dev)) return pid;
    if (fallback.empty()) fallback = pid;
  }
  return fallback;
}

[[noreturn]] void InUse(const std::string& store_path, const std::string& holder) {
  throw Error(store_path + ": store is in use by another ltt process" +
              (holder.empty() || holder == "-1" ? "" : " (pid " + holder + ")"));
}

// Before ltt locked the store file itself, a writer locked STORE.lock beside it and wrote its
// pid there (and nothing else: that is how ltt's own lock file is told from a user's file of
// that name). Such a file that a live process holds is an older ltt writing the store: refused
// like any writer. One that nothing holds was left by an older ltt that was killed: removed,
// while locked, as that ltt removed it. A file of that name that is not such a lock is a
// user's: left alone, never written, never removed.
void CheckOldLockFile(const std::string& store_path) {
  const std::string lock_path = store_path + ".lock";
  const int fd = ::open(lock_path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
  if (fd < 0) return;
  struct stat st {};
  char buf[32] = {};
  const bool regular = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size < 32;
  const ssize_t n = regular ? ::pread(fd, buf, sizeof buf - 1, 0) : 0;
  std::string text = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "";
  const std::string pid = text.substr(0, text.find('\n'));
  const bool ltt_lock = !pid.empty() && text == pid + "\n" &&
                        pid.find_first_not_of("0123456789") == std::string::npos;
  if (!ltt_lock) {
    ::close(fd);
    return;
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const bool held = errno == EWOULDBLOCK;
    ::close(fd);
    if (held) InUse(store_path, pid);
    return;
  }
  // a stale lock of an older ltt, and still the file of that name: an older ltt that opens it
  // meanwhile sees, once it has the lock, that the name is gone, and makes a new one
  struct stat named {};
  if (::lstat(lock_path.c_str(), &named) == 0 && named.st_dev == st.st_dev &&
      named.st_ino == st.st_ino)
    ::unlink(lock_path.c_str());
  ::close(fd);
}

}  // namespace

// flock, not fcntl: an flock belongs to the open file, so the kernel drops it when the
// process dies however it dies (a SIGKILLed run leaves no stale lock), closing some other
// descriptor of the file does not drop it, and two opens in one process conflict like two
// processes. SQLite's own locks on the store are fcntl locks, which on Linux neither see nor
// disturb an flock. The descriptor stays open until the store's connection has closed.
bool HasWriter(const std::string& store_path) {
  struct stat st {};
  return ::stat(store_path.c_str(), &st) == 0 && !HolderOf(st).empty();
}

StoreLock StoreLock::Acquire(const std::string& store_path) {
  // a device, a FIFO or a folder is no store; SQLite would write a -journal beside /dev/null
  struct stat named {};
  if (::lstat(store_path.c_str(), &named) == 0) {
    if (S_ISLNK(named.st_mode) && ::stat(store_path.c_str(), &named) != 0)
      throw Error(store_path +
                  ": cannot open store: it is a symbolic link to nothing (expected a regular "
                  "file or a new name)");
    if (!S_ISREG(named.st_mode)) {
      const std::string kind = S_ISDIR(named.st_mode)    ? "a directory"
                               : S_ISFIFO(named.st_mode) ? "a FIFO"
                               : S_ISCHR(named.st_mode)  ? "a character device"
                               : S_ISBLK(named.st_mode)  ? "a block device"
                               : S_ISSOCK(named.st_mode) ? "a socket"
                                                         : "not a regular file";
      throw Error(store_path + ": cannot open store: it is " + kind +
                  " (expected a regular file or a new name)");
    }
  }
  for (int attempt = 0;; ++attempt) {
    StoreLock lock;
    lock.path_ = store_path;
    // O_NONBLOCK: a FIFO put there since the check above must not hang the open
    int fd = ::open(store_path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0 && errno == ENOENT) {
      for (const char* suffix : {"-journal", "-wal", "-shm"}) {
        struct stat st {};
        if (::lstat((store_path + suffix).c_str(), &st) != 0 && errno == ENOENT)
          lock.new_beside_.push_back(store_path + suffix);
      }
      fd = ::open(store_path.c_str(), O_RDONLY | O_CLOEXEC | O_CREAT | O_EXCL | O_NOFOLLOW, 0644);
      lock.created_ = fd >= 0;
      if (fd < 0 && errno == EEXIST && attempt < 100) continue;  // another writer made it
    }
    if (fd < 0)
      throw Error(store_path + ": cannot open store: " + std::strerror(errno) +
                  " (is the folder there and writable?)");
    lock.fd_ = fd;
    struct stat locked {};
    if (::fstat(fd, &locked) != 0 || !S_ISREG(locked.st_mode))
      throw Error(store_path + ": cannot open store: it is not a regular file");
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      lock.created_ = false;  // made by us or not, it is the other writer's store now
      if (err == EWOULDBLOCK) InUse(store_path, HolderOf(locked));
      throw Error(store_path + ": cannot lock store: " + std::strerror(err));
    }
    // A writer that made the file and failed removes it before it lets go (RemoveCreated),
    // so the file we locked may no longer be the one of that name: then lock the one there now.
    if (!lock.StillNamed()) {
      if (attempt < 100) continue;
      throw Error(store_path + ": cannot lock store: the file keeps being replaced");
    }
    try {
      CheckOldLockFile(store_path);
    } catch (...) {
      lock.RemoveCreated();
      throw;
    }
    return lock;
  }
}

bool StoreLock::StillNamed() const {
  struct stat locked {};
  struct stat named {};
  return fd_ >= 0 && ::fstat(fd_, &locked) == 0 && ::stat(path_.c_str(), &named) == 0 &&
         locked.st_dev == named.st_dev && locked.st_ino == named.st_ino;
}

void StoreLock::RemoveCreated() noexcept {
  if (!created_ || !StillNamed()) return;
  // still held, so no other writer can have taken the file over meanwhile
  ::unlink(path_.c_str());
  for (const std::string& beside : new_beside_) ::unlink(beside.c_str());
  created_ = false;
}

StoreLock::StoreLock(StoreLock&& other) noexcept
    : path_(std::move(other.path_)),
      fd_(std::exchange(other.fd_, -1)),
      created_(std::exchange(other.created_, false)),
      new_beside_(std::move(other.new_beside_)) {}

StoreLock& StoreLock::operator=(StoreLock&& other) noexcept {
  if (this != &other) {
    Release();
    path_ = std::move(other.path_);
    fd_ = std::exchange(other.fd_, -1);
    created_ = std::exchange(other.created_, false);
    new_beside_ = std::move(other.new_beside_);
  }
  return *this;
}

StoreLock::~StoreLock() { Release(); }

void StoreLock::Release() noexcept {
  if (fd_ < 0) return;
  ::close(fd_);
  fd_ = -1;
}

}  // namespace ltt::store_detail
