#pragma once
/// \file random.h
/// The seeded random generators of every stochastic search in poinsot: `Random` for the
/// annealing runs, `Split_mix` for the many small per-trial streams of contact generation
/// and for deriving seeds. Each sequence depends only on the seed (std::mt19937_64, whose
/// output the C++ standard fixes, and SplitMix64, mapped to numbers by the formulas below
/// rather than by the standard library's implementation-defined distributions), so a seed
/// gives the same answer with any compiler and thread count.

#include <cstdint>
#include <random>

namespace poinsot {

/// returns the double in [0, 1) made of the top 53 of 64 random bits.
inline double unit_interval(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

/// SplitMix64 (Steele, Lea and Flood, "Fast splittable pseudorandom number generators",
/// OOPSLA 2014): a 64-bit state advanced by the golden-ratio increment and mixed. Cheap to
/// seed, so one stream per trial costs nothing.
class Split_mix {
 public:
  /// the increment of the state: 2^64 / golden ratio, odd.
  static constexpr std::uint64_t gamma = 0x9E3779B97F4A7C15ull;

  explicit Split_mix(std::uint64_t state) : m_state(state) {}

  /// returns 64 random bits: the state advanced by `gamma`, then `mix`ed.
  std::uint64_t bits() { return mix(m_state += gamma); }
  /// returns a double uniform in [0, 1) (the top 53 bits).
  double uniform() { return unit_interval(bits()); }
  /// returns SplitMix64's finaliser of `z`: a bijection of 64-bit words that scatters
  /// neighbouring inputs (Stafford's "Mix13" constants).
  static constexpr std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

 private:
  std::uint64_t m_state;
};

/// A reproducible random generator (std::mt19937_64): the stream of one annealing run.
class Random {
 public:
  explicit Random(std::uint64_t seed) : m_engine(seed) {}

  /// returns 64 random bits.
  std::uint64_t bits() { return m_engine(); }
  /// returns a double uniform in [0, 1) (the top 53 bits).
  double uniform() { return unit_interval(m_engine()); }
  /// returns a double uniform in [a, b).
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  /// returns an integer uniform in [0, n). \pre n > 0.
  std::uint64_t index(std::uint64_t n);
  /// returns a standard normal deviate (Box-Muller; one of each pair is kept).
  double normal();
  /// returns a seed for an independent child stream number `stream` (SplitMix64 of the
  /// parent seed and the stream: `Split_mix::mix(seed + (stream + 1) gamma)`), for parallel
  /// or repeated runs.
  static std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream);

 private:
  std::mt19937_64 m_engine;
};

}  // namespace poinsot
