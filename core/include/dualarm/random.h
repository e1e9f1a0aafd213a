#pragma once
/// The core's one source of randomness: a seeded generator whose draws are the same bits on every
/// platform. std::*_distribution differs between standard libraries (libstdc++ natively, libc++
/// in wasm), so the planners draw only through these functions.

#include <cstdint>

namespace dualarm {

/// SplitMix64 (Steele, Lea and Flood): 64 bits of state, every seed a good stream.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, n) for n >= 1, without bias (rejection of the short last stretch).
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);
    std::uint64_t x = next();
    while (x >= limit) x = next();
    return x % n;
  }
  /// Uniform in [0, 1), 53 bits.
  double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  std::uint64_t state_;
};

/// A seed for a part of a run, so that parts draw independent streams from one plan seed.
inline std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t part) {
  Random r(seed ^ (0xD1B54A32D192ED03ULL * (part + 1)));
  return r.next();
}

}  // namespace dualarm
