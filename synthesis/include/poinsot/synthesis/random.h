#pragma once
/// \file random.h
/// The seeded random generator of every stochastic search in poinsot. The sequence depends
/// only on the seed (std::mt19937_64, whose output the C++ standard fixes, mapped to numbers
/// by the formulas below rather than by the standard library's implementation-defined
/// distributions), so a seed gives the same answer with any compiler and thread count.

#include <cstdint>
#include <random>

namespace poinsot {

/// A reproducible random generator.
class Random {
 public:
  explicit Random(std::uint64_t seed) : m_engine(seed) {}

  /// returns 64 random bits.
  std::uint64_t bits() { return m_engine(); }
  /// returns a double uniform in [0, 1) (the top 53 bits).
  double uniform() { return static_cast<double>(m_engine() >> 11) * 0x1.0p-53; }
  /// returns a double uniform in [a, b).
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  /// returns an integer uniform in [0, n). \pre n > 0.
  std::uint64_t index(std::uint64_t n);
  /// returns a standard normal deviate (Box-Muller; one of each pair is kept).
  double normal();
  /// returns a seed for an independent child stream number `stream` (SplitMix64 of the
  /// parent seed and the stream), for parallel or repeated runs.
  static std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream);

 private:
  std::mt19937_64 m_engine;
};

}  // namespace poinsot
