// Population counts that stay inline on every x86-64: the build targets the baseline
// instruction set (no POPCNT), where std::popcount becomes a call into libgcc, and the
// feature extractors count bits many times per step. The count is the same integer either
// way; only the instructions differ.
#pragma once

#include <cstdint>

namespace ltt {

// The bits set in x, by the classic SWAR sum of bit pairs, nibbles and bytes.
constexpr int PopCount64(std::uint64_t x) {
  x = x - ((x >> 1) & 0x5555555555555555u);
  x = (x & 0x3333333333333333u) + ((x >> 2) & 0x3333333333333333u);
  x = (x + (x >> 4)) & 0x0f0f0f0f0f0f0f0fu;
  return static_cast<int>((x * 0x0101010101010101u) >> 56);
}

// The bits set in each nibble value; at namespace scope, so it is read from one place
// rather than built on the stack at every call.
inline constexpr std::uint8_t kNibbleBits[16] = {0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4};

// The bits set in a byte.
constexpr int PopCount8(std::uint8_t x) { return kNibbleBits[x & 15u] + kNibbleBits[x >> 4]; }

}  // namespace ltt
