// The project's random numbers: xoshiro256** seeded through SplitMix64, with our own
// uniform helpers. std::*_distribution is implementation-defined, so using it would make
// results depend on the standard library; these helpers are fully specified here.
#pragma once

#include <cstdint>

namespace ltt {

// SplitMix64 step: also the mixing function used to derive seeds.
constexpr std::uint64_t SplitMix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// A seed for one independent stream: (root seed, index, stream) -> 64 bits.
// Streams keep, for example, ghost randomness and exploration apart within one trial.
constexpr std::uint64_t DeriveSeed(std::uint64_t root, std::uint64_t index,
                                   std::uint64_t stream = 0) {
  std::uint64_t s = root;
  std::uint64_t a = SplitMix64(s);
  s = a ^ (index * 0xd1b54a32d192ed03ULL);
  std::uint64_t b = SplitMix64(s);
  s = b ^ (stream * 0x8cb92ba72f3d8dd7ULL);
  return SplitMix64(s);
}

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) { Seed(seed); }

  void Seed(std::uint64_t seed) {
    std::uint64_t s = seed;
    for (auto& word : state_) word = SplitMix64(s);
  }

  std::uint64_t Next() {
    const std::uint64_t result = Rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = Rotl(state_[3], 45);
    return result;
  }

  // Uniform double in [0, 1) with 53 random bits.
  double Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }

  // Uniform integer in [0, n), n > 0, without modulo bias (Lemire's method).
  std::uint32_t Below(std::uint32_t n) {
    std::uint64_t m = static_cast<std::uint64_t>(Next32()) * n;
    auto low = static_cast<std::uint32_t>(m);
    if (low < n) {
      const std::uint32_t threshold = (0u - n) % n;
      while (low < threshold) {
        m = static_cast<std::uint64_t>(Next32()) * n;
        low = static_cast<std::uint32_t>(m);
      }
    }
    return static_cast<std::uint32_t>(m >> 32);
  }

  // True with probability p.
  bool Bernoulli(double p) { return Uniform() < p; }

 private:
  static constexpr std::uint64_t Rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint32_t Next32() { return static_cast<std::uint32_t>(Next() >> 32); }

  std::uint64_t state_[4];
};

}  // namespace ltt
