#pragma once
/// \file
/// \brief A seeded random generator whose draws are the same on every platform and standard
/// library: std::mt19937_64 (whose output the standard fixes) with our own mappings to
/// integers and reals (the std distributions are implementation-defined).

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace multigoal {

/// \brief One seed from a seed and a stream index (a query, a sampler), so that streams draw
/// independently: SplitMix64's finaliser (Steele, Lea and Flood 2014) over
/// seed * 0x9E3779B97F4A7C15 + stream + 1.
inline std::uint64_t mixSeeds(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ULL + stream + 1;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  /// \brief A uniform double in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// \brief A uniform double in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// \brief A uniform integer in [0, n), n > 0, without modulo bias.
  std::uint64_t index(std::uint64_t n) {
    const std::uint64_t limit =
        std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
    std::uint64_t x;
    do {
      x = engine_();
    } while (x >= limit);
    return x % n;
  }
  /// \brief A standard normal draw (Box-Muller on our own uniforms).
  double normal();

  std::mt19937_64& engine() { return engine_; }

 private:
  std::mt19937_64 engine_;
};

inline double Random::normal() {
  double u1;
  do {
    u1 = uniform();
  } while (u1 <= 0.0);
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace multigoal
