// 64-bit FNV-1a (Fowler, Noll & Vo): a fast, fully specified hash of bytes, for names and
// texts whose hash must be the same on every machine and in every version.
//
// Fnv1a64LegacyBasis is the same hash from an offset basis that lost its last digit
// (1469598103934665603 instead of 14695981039346656037). Experiment config hashes and the
// seeds of teacher jobs were first derived with it, and stored results are keyed by them, so
// it stays, under a name that says so; new uses take Fnv1a64.
#pragma once

#include <cstdint>
#include <string_view>

namespace ltt {

inline constexpr std::uint64_t kFnv1aPrime = 1099511628211ULL;
inline constexpr std::uint64_t kFnv1aOffsetBasis = 14695981039346656037ULL;
inline constexpr std::uint64_t kFnv1aLegacyOffsetBasis = 1469598103934665603ULL;

constexpr std::uint64_t Fnv1a64From(std::uint64_t basis, std::string_view bytes) {
  std::uint64_t h = basis;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= kFnv1aPrime;
  }
  return h;
}

constexpr std::uint64_t Fnv1a64(std::string_view bytes) {
  return Fnv1a64From(kFnv1aOffsetBasis, bytes);
}

constexpr std::uint64_t Fnv1a64LegacyBasis(std::string_view bytes) {
  return Fnv1a64From(kFnv1aLegacyOffsetBasis, bytes);
}

}  // namespace ltt
