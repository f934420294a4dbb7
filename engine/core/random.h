// Seeded random streams. A stream is derived from (pipeline seed, system name, entity, tick,
// stream index) rather than carried between ticks, so systems stay stateless and a run repeats
// bit for bit under any executor, and after a resume.
#pragma once

#include <cmath>
#include <cstdint>
#include <string_view>

namespace ohprl {

/// 64-bit FNV-1a: a stable hash of a name (std::hash is not stable across implementations).
[[nodiscard]] constexpr std::uint64_t stable_hash(std::string_view text) noexcept {
  std::uint64_t h = 14695981039346656037ull;
  for (char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

/// SplitMix64 finaliser: decorrelates nearby inputs.
[[nodiscard]] constexpr std::uint64_t mix64(std::uint64_t x) noexcept {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

/// xoshiro256** with platform-independent distributions (std:: distributions are not).
class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed) noexcept {
    std::uint64_t s = seed;
    for (auto& word : state_) word = s = mix64(s);
  }
  /// The stream for one (seed, key, entity, tick, index) combination.
  static RandomStream derive(std::uint64_t seed, std::uint64_t key, std::uint64_t entity,
                             std::uint64_t tick, std::uint64_t index = 0) noexcept {
    std::uint64_t h = mix64(seed);
    h = mix64(h ^ key);
    h = mix64(h ^ entity);
    h = mix64(h ^ tick);
    return RandomStream(mix64(h ^ index));
  }

  std::uint64_t next_u64() noexcept {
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
  /// Uniform in [0, 1) with 53 random bits.
  double uniform() noexcept { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [0, n) (n > 0), without modulo bias worth caring about for n << 2^64.
  std::uint64_t below(std::uint64_t n) noexcept {
    return static_cast<std::uint64_t>((static_cast<unsigned __int128>(next_u64()) * n) >> 64);
  }
  /// Standard normal by Box-Muller; uses two uniforms per call so no state is cached.
  double normal() noexcept {
    const double u1 = 1.0 - uniform();  // (0, 1]: log stays finite
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }
  double normal(double mean, double stddev) noexcept { return mean + stddev * normal(); }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) noexcept { return (x << k) | (x >> (64 - k)); }
  std::uint64_t state_[4];
};

}  // namespace ohprl
