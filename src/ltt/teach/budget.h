// The advice budget of one trial: B pieces of advice, never reset between episodes. The
// advising session (advising_session.h) is the only place that spends it, so no teacher can
// overspend.
#pragma once

#include "ltt/core/check.h"

namespace ltt {

class Budget {
 public:
  explicit Budget(int total) : total_(total) { LTT_CHECK_GE(total, 0); }
  int total() const { return total_; }
  int used() const { return used_; }
  int remaining() const { return total_ - used_; }
  bool exhausted() const { return used_ >= total_; }
  void Spend() {
    LTT_CHECK_GT(remaining(), 0);
    ++used_;
  }

 private:
  int total_;
  int used_ = 0;
};

}  // namespace ltt
