// Counts heap allocations: a test binary that compiles allocation_counter.cc into itself
// replaces the global operator new, and AllocationCount() tells how many have happened.
// Only for tests that check a hot path allocates nothing; do not link it anywhere else.
#pragma once

namespace ltt::testing {

long AllocationCount();

}  // namespace ltt::testing
