#pragma once
// A small, fast random stream whose sequence is the same on every platform and
// standard library (std::uniform_int_distribution is implementation-defined),
// so that a seed and an iteration limit reproduce a run exactly.

#include <cstdint>

namespace ails::solver {

class Random {
 public:
  explicit Random(std::uint64_t seed) {
    std::uint64_t s = seed;
    for (auto& word : state_) word = splitMix(s);
  }

  // xoshiro256** (Blackman and Vigna).
  std::uint64_t next() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  // Uniform in [0, bound), bound > 0 (Lemire's multiply-shift, bias below 2^-32 for our bounds).
  int below(int bound) {
    return static_cast<int>((static_cast<unsigned __int128>(next()) * static_cast<std::uint64_t>(bound)) >> 64);
  }
  // Uniform in [lo, hi], lo <= hi.
  int between(int lo, int hi) { return lo + below(hi - lo + 1); }
  // Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  // The four state words, for JIT-compiled heuristics that draw inline
  // (jit/Lowering.cpp repeats next() exactly).
  std::uint64_t* stateWords() { return state_; }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t splitMix(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  std::uint64_t state_[4];
};

}  // namespace ails::solver
