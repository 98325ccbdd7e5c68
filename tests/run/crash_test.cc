// Crash safety of `ltt run`: the real binary, killed with SIGKILL at random moments and
// resumed each time, ends with the store an uninterrupted run makes, and never redoes (or
// loses) a trial it had stored before a kill.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <random>
#include <thread>

#include "ltt/core/error.h"
#include "ltt/store/result_store.h"
#include "run_test_util.h"

namespace ltt {
namespace {

using testing::Artifacts;
using testing::RecordsWithoutSeconds;
using testing::TempDir;
using testing::WriteFile;
using Clock = std::chrono::steady_clock;

// 2 trained acting instances and 16 trial jobs of a few hundred episodes with the (slower)
// custom features: a few seconds on 2 cores.
constexpr const char* kCrashExperiment =
    "[experiment]\nname = \"crash\"\nseed = 5\ntrials = 8\n"
    "[protocol]\nepisodes = 200\neval_every = 100\neval_games = 3\n"
    "[[acting]]\nname = \"q\"\ncount = 2\nepisodes = 100\neval_games = 3\n"
    "[[arm]]\nname = \"none\"\nstudent = \"sarsa:custom\"\n"
    "[[arm]]\nname = \"every\"\nstudent = \"sarsa:custom\"\nteacher = \"every:n=4\"\nacting = "
    "\"q\"\n"
    "acting_per_trial = true\nbudget = 200\n";
constexpr int kCrashJobs = 2 + 16;

// `ltt run FILE --store STORE -j 2`, its output appended to `log`.
class Child {
 public:
  Child(const std::string& experiment, const std::string& store, const std::string& log) {
    // everything the child needs is built before fork: after it, only exec-safe calls
    args_ = {LTT_BINARY, "run", experiment, "--store", store, "-j", "2"};
    for (std::string& a : args_) argv_.push_back(a.data());
    argv_.push_back(nullptr);
    pid_ = fork();
    if (pid_ == 0) {
      const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      if (fd >= 0) {
        dup2(fd, STDOUT_FILENO);
        dup2(fd, STDERR_FILENO);
      }
      execv(argv_[0], argv_.data());
      _exit(127);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  ~Child() {
    if (pid_ > 0 && !status_) {
      kill(pid_, SIGKILL);
      Wait();
    }
  }

  bool started() const { return pid_ > 0; }
  // Waits until `ready()` (polled) and then for `delay`, and kills the child unless it ended
  // first; true when the kill ended it.
  bool KillAfter(
      std::chrono::duration<double> delay,
      const std::function<bool()>& ready = [] { return true; }) {
    while (!ready()) {
      if (Poll()) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    const auto deadline = Clock::now() + delay;
    while (Clock::now() < deadline) {
      if (Poll()) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (Poll()) return false;
    kill(pid_, SIGKILL);
    const int status = Wait();
    return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
  }
  // The exit code of a run left to finish (-1 if it did not exit normally).
  int Finish() {
    const int status = status_ ? *status_ : Wait();
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  bool Poll() {
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) status_ = status;
    return status_.has_value();
  }
  int Wait() {
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    status_ = status;
    return status;
  }

  std::vector<std::string> args_;
  std::vector<char*> argv_;
  pid_t pid_ = -1;
  std::optional<int> status_;
};

using Key = std::pair<std::string, int>;

// The finished records of a killed run's store. A kill during the store's creation may leave
// no file, an empty one or one a reader cannot open before the next run recovers it: those
// hold nothing, and once something was witnessed, finding nothing fails the test as "lost".
std::map<Key, TrialRecord> FinishedRecords(const std::string& store) {
  std::map<Key, TrialRecord> out;
  try {
    std::error_code ec;
    if (!std::filesystem::exists(store, ec) || std::filesystem::file_size(store, ec) == 0)
      return out;
    for (TrialRecord& r : ResultStore::OpenReadOnly(store).Load())
      if (!r.failed) out.emplace(Key{r.arm, r.trial}, std::move(r));
  } catch (const Error&) {
    out.clear();
  }
  return out;
}

// How many finished records a live run's store holds; 0 while it is being created.
std::size_t FinishedCount(const std::string& store) {
  try {
    std::error_code ec;
    if (!std::filesystem::exists(store, ec) || std::filesystem::file_size(store, ec) == 0) return 0;
    return ResultStore::OpenReadOnly(store).Finished().size();
  } catch (const Error&) {
    return 0;  // schema not yet committed by the child
  }
}

TEST(CrashTest, KilledRunsResumeToTheUninterruptedStore) {
  TempDir dir;
  const std::string experiment = WriteFile(dir, "crash.toml", kCrashExperiment);
  const std::string log = dir.File("log.txt");

  const auto start = Clock::now();
  Child reference(experiment, dir.File("reference.db"), log);
  ASSERT_TRUE(reference.started());
  ASSERT_EQ(reference.Finish(), 0) << testing::ReadBytes(log);
  const double uninterrupted = std::chrono::duration<double>(Clock::now() - start).count();
  ASSERT_EQ(RecordsWithoutSeconds(dir.File("reference.db")).size(),
            static_cast<std::size_t>(kCrashJobs));

  // Every other kill comes at a random moment in proportion to the uninterrupted time (the
  // first one early enough to hit the store's creation); the others just after the run has
  // stored something new, so the runs make progress however loaded the machine is.
  const std::string store = dir.File("crashed.db");
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> fraction(0.03, 0.12), jitter(0.0, 0.02);
  std::map<Key, TrialRecord> witnessed;  // every finished record seen after some kill
  int kills = 0, runs = 0, progress_kills = 0;
  std::size_t finished_at_last_kill = 0;
  while (kills < 8) {
    const bool after_progress = kills % 2 == 1;
    // not below 50 ms, which covers starting the process and opening the store
    const double delay = kills == 0       ? 0.01
                         : after_progress ? jitter(rng)
                                          : std::max(0.05, fraction(rng) * uninterrupted);
    const std::size_t before = finished_at_last_kill;
    Child run(experiment, store, log);
    ASSERT_TRUE(run.started());
    ++runs;
    const auto ready = [&] { return !after_progress || FinishedCount(store) > before; };
    if (!run.KillAfter(std::chrono::duration<double>(delay), ready)) {
      ASSERT_EQ(run.Finish(), 0) << testing::ReadBytes(log);
      break;  // finished before its kill: nothing left to interrupt
    }
    ++kills;
    progress_kills += after_progress ? 1 : 0;
    const std::map<Key, TrialRecord> now = FinishedRecords(store);
    for (const auto& [key, record] : witnessed) {
      const auto it = now.find(key);
      ASSERT_NE(it, now.end()) << key.first << " #" << key.second << " was lost after kill "
                               << kills;
      EXPECT_EQ(it->second, record)
          << key.first << " #" << key.second << " changed after kill " << kills;
    }
    witnessed.insert(now.begin(), now.end());
    finished_at_last_kill = now.size();
  }
  EXPECT_GE(kills, 5);
  EXPECT_LT(finished_at_last_kill, static_cast<std::size_t>(kCrashJobs))
      << "the kills must interrupt work";
  EXPECT_GE(witnessed.size(), static_cast<std::size_t>(progress_kills))
      << "a stored record survives its kill";

  Child last(experiment, store, log);
  ASSERT_TRUE(last.started());
  ++runs;
  ASSERT_EQ(last.Finish(), 0) << testing::ReadBytes(log);

  EXPECT_EQ(RecordsWithoutSeconds(store), RecordsWithoutSeconds(dir.File("reference.db")));
  EXPECT_EQ(Artifacts(store), Artifacts(dir.File("reference.db")));
  // a redone trial would carry a new `seconds`: every witnessed record is exactly as it was
  const ResultStore final_store = ResultStore::OpenReadOnly(store);
  for (const auto& [key, record] : witnessed)
    EXPECT_EQ(final_store.Get(key.first, key.second), record)
        << key.first << " #" << key.second << " was redone";
  RecordProperty("kills", kills);
  RecordProperty("runs", runs);
  RecordProperty("witnessed", static_cast<int>(witnessed.size()));
  std::printf(
      "crash test: %d kills (%d after progress), %d runs, %zu records witnessed, uninterrupted run "
      "%.2f s, total %.2f s\n",
      kills, progress_kills, runs, witnessed.size(), uninterrupted,
      std::chrono::duration<double>(Clock::now() - start).count());
}

}  // namespace
}  // namespace ltt
