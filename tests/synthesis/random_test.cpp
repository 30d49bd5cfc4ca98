// The seeded random generators (synthesis/random.h): reproducible, in range, and the
// sequences their references fix.

#include <poinsot/geometry/error.h>
#include <poinsot/synthesis/random.h>

#include <gtest/gtest.h>

#include <cstdint>

namespace poinsot {
namespace {

/// expects two generators seeded alike to give the same 1000 uniforms, all in [0, 1).
template <class Generator>
void expect_same_uniforms_in_range(Generator& a, Generator& b) {
  for (int k = 0; k < 1000; ++k) {
    const double u = a.uniform();
    EXPECT_EQ(u, b.uniform());
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
}

TEST(RandomGenerator, IsReproducibleAndInRange) {
  Random a(11), b(11);
  expect_same_uniforms_in_range(a, b);
  for (int k = 0; k < 1000; ++k) {
    const auto i = a.index(7);
    EXPECT_EQ(i, b.index(7));
    EXPECT_LT(i, 7u);
  }
  // The first output of mt19937_64 with the standard's default seed is fixed by the standard.
  Random standard(5489u);
  EXPECT_EQ(standard.bits(), 14514284786278117030ULL);
  EXPECT_NE(Random::derive_seed(1, 0), Random::derive_seed(1, 1));
  // Normal deviates: mean about 0 and variance about 1.
  Random normal(3);
  double sum = 0.0, sum2 = 0.0;
  for (int k = 0; k < 20000; ++k) {
    const double x = normal.normal();
    sum += x, sum2 += x * x;
  }
  EXPECT_NEAR(sum / 20000, 0.0, 0.03);
  EXPECT_NEAR(sum2 / 20000, 1.0, 0.04);
  EXPECT_THROW(normal.index(0), Error);
}

TEST(SplitMix, MatchesTheReferenceSequence) {
  // Vigna's splitmix64.c from state 0.
  Split_mix from_zero(0);
  EXPECT_EQ(from_zero.bits(), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(from_zero.bits(), 0x6E789E6AA1B965F4ull);
  EXPECT_EQ(from_zero.bits(), 0x06C45D188009454Full);
  // derive_seed is the SplitMix64 output number `stream` from the seed.
  EXPECT_EQ(Random::derive_seed(1, 0), 10451216379200822465ull);
  EXPECT_EQ(Random::derive_seed(42, 7), 14769051326987775908ull);
  Split_mix a(5), b(5);
  expect_same_uniforms_in_range(a, b);
}

}  // namespace
}  // namespace poinsot
