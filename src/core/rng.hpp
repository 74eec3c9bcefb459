#pragma once
// Seeded pseudo-random numbers. Every random choice in the core goes through an Rng
// built from an explicit seed, so a replayed trace rebuilds the same scene bit for bit.
// xoshiro256** seeded through splitmix64; the distributions are written out here rather
// than taken from <random>, whose distributions differ between standard libraries.
#include <cstdint>
#include <cmath>

namespace bs {

class Rng {
public:
  explicit Rng(std::uint64_t seed = 0x5eedb10c5ce7c4ULL) { reseed(seed); }

  void reseed(std::uint64_t seed) {
    for (auto& s : m_state) {
      seed += 0x9e3779b97f4a7c15ULL;
      std::uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      s = z ^ (z >> 31);
    }
  }

  std::uint64_t next_u64() {
    const std::uint64_t result = rotl(m_state[1] * 5, 7) * 9;
    const std::uint64_t t = m_state[1] << 17;
    m_state[2] ^= m_state[0];
    m_state[3] ^= m_state[1];
    m_state[1] ^= m_state[2];
    m_state[0] ^= m_state[3];
    m_state[2] ^= t;
    m_state[3] = rotl(m_state[3], 45);
    return result;
  }

  // Uniform in [0, 1), 53 bits.
  double uniform() { return double(next_u64() >> 11) * 0x1.0p-53; }
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n), n > 0 (Lemire's multiply-shift; bias is below 2^-32 for n < 2^32).
  std::uint32_t below(std::uint32_t n) {
    return std::uint32_t((std::uint64_t(std::uint32_t(next_u64() >> 32)) * n) >> 32);
  }
  // Standard normal through Box-Muller (one value per call; simple and deterministic).
  double normal() {
    double u1 = uniform();
    if (u1 < 1e-300) u1 = 1e-300;
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }
  double normal(double mean, double sigma) { return mean + sigma * normal(); }

  // A child generator for an independent sub-task (e.g. one per cluster), so that adding
  // draws in one sub-task does not shift the numbers of the next.
  Rng fork(std::uint64_t salt) { return Rng(next_u64() ^ (salt * 0xd1342543de82ef95ULL)); }

private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t m_state[4];
};

}  // namespace bs
