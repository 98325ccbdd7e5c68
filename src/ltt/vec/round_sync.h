// The handshake of one round of a vector environment's step: the calling thread starts a
// round, every worker does its slice, the calling thread waits until all are done.
//
// A round of 64 Pac-Man steps takes a few tens of microseconds, about as long as waking a
// thread blocked in the kernel, so a blocking barrier halves the gain of a second thread.
// Both sides therefore spin first (a few tens of microseconds, a pause instruction per
// check) and only then block on the atomic, so that a quick round never sleeps while an idle
// vector environment (the caller busy in Python between steps) costs no CPU for long.
#pragma once

#include <atomic>
#include <cstdint>

namespace ltt {

class RoundSync {
 public:
  explicit RoundSync(int workers) : workers_(workers) {}

  // Caller: starts round `round` + 1; the job it describes must be written before.
  void Start() {
    pending_.store(workers_, std::memory_order_relaxed);
    round_.fetch_add(1, std::memory_order_release);
    round_.notify_all();
  }
  // Caller: returns once every worker has finished the current round.
  void WaitDone() {
    int spins = 0;
    for (int left; (left = pending_.load(std::memory_order_acquire)) != 0;) {
      if (spins < kSpins) {
        ++spins;
        Pause();
      } else {
        pending_.wait(left, std::memory_order_acquire);
      }
    }
  }

  // Worker: waits for the round after `seen` and returns its number.
  std::uint64_t WaitStart(std::uint64_t seen) {
    int spins = 0;
    for (;;) {
      const std::uint64_t now = round_.load(std::memory_order_acquire);
      if (now != seen) return now;
      if (spins < kSpins) {
        ++spins;
        Pause();
      } else {
        round_.wait(seen, std::memory_order_acquire);
      }
    }
  }
  // Worker: its slice of the current round is done.
  void Finish() {
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) pending_.notify_one();
  }

 private:
  // about 50 microseconds of pause instructions before blocking
  static constexpr int kSpins = 4000;
  static void Pause() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }

  const int workers_;
  std::atomic<std::uint64_t> round_{0};
  std::atomic<int> pending_{0};
};

}  // namespace ltt
