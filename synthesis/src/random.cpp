#include <poinsot/geometry/error.h>
#include <poinsot/synthesis/random.h>

#include <cmath>
#include <numbers>

namespace poinsot {

std::uint64_t Random::index(std::uint64_t n) {
  if (n == 0) throw Error("random index of an empty range");
  // Rejection of the biased top range (Lemire's bound), so that every index is equally likely.
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n + 1) % n;
  std::uint64_t value = m_engine();
  while (value > limit) value = m_engine();
  return value % n;
}

double Random::normal() {
  // Box-Muller on (0, 1] x [0, 1).
  const double u1 = 1.0 - uniform();
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

std::uint64_t Random::derive_seed(std::uint64_t seed, std::uint64_t stream) {
  return Split_mix::mix(seed + Split_mix::gamma * (stream + 1));
}

}  // namespace poinsot
