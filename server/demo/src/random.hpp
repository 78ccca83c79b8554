#pragma once
#include <cstdint>

namespace synopset::demo {

/// Counter-based random numbers: a stream per (seed, a, b), so any frame and nucleotide can be made
/// independently and the result does not depend on threads.
class Random {
 public:
  Random(std::uint64_t seed, std::uint64_t a, std::uint64_t b)
      : state_(mix(seed ^ mix(a * 0x9e3779b97f4a7c15ull + 0x632be59bd9b4e019ull) ^
                   mix(b + 0x94d049bb133111ebull))) {}
  std::uint64_t next() { return mix(state_ += 0x9e3779b97f4a7c15ull); }
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Approximately standard normal (sum of four uniforms, scaled): cheap and smooth enough for noise.
  double normal() {
    const std::uint64_t x = next();
    const double s = static_cast<double>(x & 0xffff) + static_cast<double>((x >> 16) & 0xffff) +
                     static_cast<double>((x >> 32) & 0xffff) + static_cast<double>(x >> 48);
    return (s / 65536.0 - 2.0) * 1.7320508075688772;
  }

 private:
  static std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  std::uint64_t state_;
};

}  // namespace synopset::demo
