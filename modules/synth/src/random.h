#pragma once
// Deterministic randomness for the synthesiser: a small counter-based generator and lattice
// value noise whose results depend only on (seed, coordinates), never on thread order or the
// standard library's distribution implementations, so a seed reproduces every file bit for bit.
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace recto::synth::detail {

/// SplitMix64 finaliser: a good 64-bit mix of one word.
inline std::uint64_t mix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// Hash of several words (order matters).
inline std::uint64_t hashWords(std::uint64_t a, std::uint64_t b = 0, std::uint64_t c = 0, std::uint64_t d = 0) {
  return mix64(mix64(mix64(mix64(a) ^ b) ^ c) ^ d);
}

/// Uniform double in [0, 1) from a hash.
inline double unitFromHash(std::uint64_t h) { return double(h >> 11) * (1.0 / 9007199254740992.0); }

/// A sequential generator (SplitMix64 stream): use one per independent purpose, seeded by hashWords.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    state_ += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1).
  double uniform() { return unitFromHash(next()); }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [lo, hi].
  int integer(int lo, int hi) { return lo + int(next() % std::uint64_t(hi - lo + 1)); }
  /// Standard normal (Box–Muller, one value per call).
  double normal() {
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

 private:
  std::uint64_t state_;
};

/// Value noise on the integer lattice, smooth (quintic fade), range about [-1, 1].
inline double valueNoise(std::uint64_t seed, double x, double y) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = std::int64_t(fx), iy = std::int64_t(fy);
  const double tx = x - fx, ty = y - fy;
  auto corner = [&](std::int64_t dx, std::int64_t dy) {
    return unitFromHash(hashWords(seed, std::uint64_t(ix + dx), std::uint64_t(iy + dy))) * 2.0 - 1.0;
  };
  const double sx = tx * tx * tx * (tx * (tx * 6 - 15) + 10), sy = ty * ty * ty * (ty * (ty * 6 - 15) + 10);
  const double a = corner(0, 0) + sx * (corner(1, 0) - corner(0, 0));
  const double b = corner(0, 1) + sx * (corner(1, 1) - corner(0, 1));
  return a + sy * (b - a);
}

/// Fractal sum of `octaves` value noises; `scale` is the feature size of the first octave.
inline double fbm(std::uint64_t seed, double x, double y, double scale, int octaves, double gain = 0.5) {
  // Each octave is rotated (by about 37 degrees) so that the lattice does not show.
  double sum = 0, amp = 1, norm = 0, f = 1.0 / scale;
  const double c = 0.7986, s = 0.6018;
  for (int o = 0; o < octaves; ++o) {
    sum += amp * valueNoise(seed + std::uint64_t(o) * 7919u, x * f, y * f);
    norm += amp;
    amp *= gain;
    f *= 2.03;
    const double rx = c * x - s * y;
    y = s * x + c * y;
    x = rx;
  }
  return sum / norm;
}

inline double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

}  // namespace recto::synth::detail
