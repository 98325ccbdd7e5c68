// The pieces every line-based file format of ltt shares (policy and teacher files): error
// locations, trimming, strict finite numbers, exact number printing, whole-file reads and
// writes that never leave a partial file behind and never replace anything but a regular file.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace ltt {

// Throws ltt::Error("source:line: what").
[[noreturn]] void FailAt(const std::string& source, int line, const std::string& what);

// Without leading and trailing spaces, tabs and carriage returns.
std::string Trim(const std::string& s);

// The whole of `text` as a finite double in the one number grammar (number.h); else
// ltt::Error "source:line: what 'text' is not a number (expected ...)" (or "... is not
// finite", "... is out of range ...").
double ParseFiniteNumber(const std::string& source, int line, const std::string& what,
                         const std::string& text);

// The largest bias or weight a policy or teacher file may hold: beyond any trained one's, and
// small enough that the Q-values stay finite.
inline constexpr double kMaxWeightMagnitude = 1e100;

// A weight, bias or rho of a policy or teacher file: ParseFiniteNumber, and no larger in
// magnitude than kMaxWeightMagnitude, else ltt::Error "source:line: what '...' is out of range".
double ParseWeight(const std::string& source, int line, const std::string& what,
                   const std::string& text);

// Enough digits to read back the same double (%.17g).
std::string ExactNumber(double v);

// The most ReadTextFile reads by default (policy, teacher, maze and experiment files): far
// above any real one (a policy is a few kilobytes), small enough that a wrong path (a device
// such as /dev/zero, a log, a disk image) fails at once instead of filling the memory.
inline constexpr std::size_t kMaxTextFileBytes = std::size_t{16} << 20;

// Recorded trajectories (ltt replay) run longer than any policy: a larger bound of their own.
inline constexpr std::size_t kMaxTrajectoryBytes = std::size_t{64} << 20;

// The file's bytes; ltt::Error "path: cannot open <what>" when it cannot be read (also for a
// directory) and "path: the <what> is larger than 16 MiB ..." past `max_bytes`, found by
// reading at most max_bytes + 1 bytes, so endless devices and pipes end too.
std::string ReadTextFile(const std::string& path, const std::string& what,
                         std::size_t max_bytes = kMaxTextFileBytes);

// "16 MiB", "512 KiB" or "300 bytes", for errors about sizes.
std::string SizeText(std::size_t bytes);

// Refuses a path that exists and is not a regular file: throws ltt::Error "path: cannot write
// <what>: it is a FIFO (only a regular file or a new name is written)" for a directory, FIFO,
// device, socket or symbolic link. A symbolic link is refused, not followed (even to a regular
// file), so an output never lands somewhere other than the path given.
void CheckReplaceable(const std::string& path, const std::string& what);

// What a path that exists and is not a regular file is, for errors ("a FIFO", "a directory",
// "a symbolic link", ...); "" for a regular file or no file. The path itself is looked at
// (lstat): a symbolic link is "a symbolic link" wherever it points.
std::string KindOf(const std::string& path);

// Refuses an input that is not a regular file before anything opens it (opening a FIFO waits
// for a writer forever, a device may never end): throws ltt::Error "path: cannot read <what>:
// it is a FIFO (expected a regular file)". A symbolic link is followed (to a regular file it is
// fine; dangling, it is refused). A path that does not exist passes: the caller says so.
void CheckRegularInput(const std::string& path, const std::string& what);

// True when a and b are one file: both exist and have the same device and inode (a hard link,
// a symbolic link, "./x" and "x"), or neither exists and both name the same place.
bool SameFile(const std::string& a, const std::string& b);

// A file that a command reads (role: "store", "acting policy", ...) or writes as well.
struct NamedFile {
  std::string path, role;
};

// Refuses an output that is one of the command's other files, compared by device and inode,
// not by name (SameFile): throws ltt::Error "output: cannot write <what>: it is the same file as
// the <role> <path>", so no command replaces its own input or writes two outputs to one file.
void CheckNotSameFile(const std::string& output, const std::string& what,
                      const std::vector<NamedFile>& others);

// Creates a new, empty file beside `path` whose name (path + ".tmp-" + random letters) did not
// exist before, nor did that name followed by any of `also_free` (e.g. "-wal" for a store), and
// returns its name. Never touches an existing file. Throws ltt::Error "path: cannot write
// <what> (is the folder there and writable?)" when it cannot.
std::string CreateUniqueBeside(const std::string& path, const std::string& what,
                               const std::vector<std::string>& also_free = {});

// Fails early, before hours of work whose result could not be saved: throws ltt::Error
// "path: cannot write <what> here (is the folder there and writable?)" unless a file can be
// created beside `path` (a uniquely named probe, removed again), and refuses what
// CheckReplaceable refuses.
void CheckWritable(const std::string& path, const std::string& what);

// A file written through a uniquely named temporary beside it (CreateUniqueBeside) and renamed
// over `path` by Commit(), so a reader sees the old file or the whole new one, never a part.
// Every write is checked: a full disk or a file-size limit throws ltt::Error "path: writing
// the <what> failed: <reason>". Destroyed without Commit() (an error, an exception) it removes
// its temporary and leaves `path` as it was. `path` must be a regular file or a new name
// (CheckReplaceable).
class AtomicFile {
 public:
  AtomicFile(std::string path, std::string what);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void Write(std::string_view bytes);
  // Writes out, syncs, closes and renames over `path`.
  void Commit();
  const std::string& temporary() const { return tmp_; }

 private:
  void Flush();
  [[noreturn]] void Fail(const std::string& what_failed, int error);

  std::string path_, what_, tmp_, buffer_;
  int fd_ = -1;
  bool committed_ = false;
};

// The whole of `text` as one AtomicFile. `what` names the file in errors, e.g. "policy file".
void WriteTextFileAtomically(const std::string& path, const std::string& text,
                             const std::string& what);

}  // namespace ltt
