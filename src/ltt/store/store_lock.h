// One writer per store. Two `ltt run`s of one store would both run the jobs not stored yet
// and the second to finish each would fail on "already stored"; two merges to one output
// would both build it. So whoever writes a store first takes an advisory lock on the store
// file itself, and a second writer is refused at once, naming the holder's pid. The lock
// belongs to the file (its device and inode), not to the name it was reached by: a symbolic
// link or a hard link to a store that is being written is refused like the store's own name.
// Readers take no lock: SQLite lets them read beside the writer.
#pragma once

#include <sys/types.h>

#include <string>
#include <utility>
#include <vector>

namespace ltt::store_detail {

// True when some process holds the lock of the store file (a writer has it open), as the
// kernel lists it in /proc/locks; it opens nothing.
bool HasWriter(const std::string& store_path);

class StoreLock {
 public:
  StoreLock() = default;  // holds nothing (a read-only store)
  // Takes the lock of the store file `store_path`, creating it empty when there is no file of
  // that name, or throws ltt::Error "<store_path>: store is in use by another ltt process
  // (pid N)". Refuses a path that is not a regular file (a device, a FIFO, a folder, a
  // symbolic link to nothing) before opening it.
  static StoreLock Acquire(const std::string& store_path);

  StoreLock(StoreLock&& other) noexcept;
  StoreLock& operator=(StoreLock&& other) noexcept;
  StoreLock(const StoreLock&) = delete;
  StoreLock& operator=(const StoreLock&) = delete;
  ~StoreLock();  // releases the lock

  // True when Acquire made the (empty) file.
  bool created() const { return created_; }
  // True while `store_path` still names the locked file.
  bool StillNamed() const;
  // When Acquire made the file and the name still leads to it: removes it, and the -journal,
  // -wal and -shm files beside it that were not there before Acquire, so a command that failed
  // leaves nothing behind. Call it after the store's connection has closed.
  void RemoveCreated() noexcept;

 private:
  void Release() noexcept;

  std::string path_;
  int fd_ = -1;
  bool created_ = false;
  std::vector<std::string> new_beside_;  // the names beside a created store that were free
};

}  // namespace ltt::store_detail
