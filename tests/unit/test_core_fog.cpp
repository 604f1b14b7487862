// The fog unit's fixed-point core (rtl_model/core/fog.h) against the real formulas of
// docs/arithmetic.md (Fog), computed in double: the table, 2^-x, the per-triangle constants at
// their edges, and f9 on random triangles.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "rtl_model/core/fixed.h"
#include "rtl_model/core/fog.h"

namespace {

using rg1::core::FogCoeffs;
using rg1::core::FogFunc;
using rg1::core::FogKind;
using rg1::core::fog_coeffs;
using rg1::core::fog_f9;

constexpr int64_t kQOne = int64_t{1} << 40;  // Q = 1.0 with the planes' 16 extra bits

// f9 of the contract's formula in double, at d = d_max·dq/q exactly.
int reference_f9(FogKind kind, double start, double end, double density, double d) {
  double f = 0;
  density = density > 0 ? density : 0;
  switch (kind) {
    case FogKind::Off: return 0;
    case FogKind::Linear: f = start == end ? (d >= start ? 1 : 0) : (d - start) / (end - start); break;
    case FogKind::Exp: f = 1 - std::exp(-density * d); break;
    case FogKind::Exp2: f = 1 - std::exp(-(density * d) * (density * d)); break;
  }
  f = f > 0 ? (f < 1 ? f : 1) : 0;
  return static_cast<int>(std::floor(f * 256 + 0.5));
}

TEST(FogCore, TableIsCorrectlyRounded) {
  EXPECT_EQ(rg1::core::kFogExp2Table[0], 1u << 24);
  EXPECT_EQ(rg1::core::kFogExp2Table[256], 1u << 23);
  for (int j = 0; j <= 256; ++j) {
    const double exact = std::ldexp(std::exp2(-j / 256.0), 24);
    EXPECT_LE(std::fabs(rg1::core::kFogExp2Table[j] - exact), 0.5) << j;
  }
}

// Every x of the u5.16 domain: the interpolated table within 2^-20 relative (its interpolation
// error) plus 2 units of 2^-24 (entry, interpolation rounding and shift truncation).
TEST(FogCore, Exp2NegIsWithinItsBound) {
  double worst = 0;
  for (uint32_t x = 0; x < (32u << 16); ++x) {
    const double exact = std::ldexp(std::exp2(-static_cast<double>(x) / 65536.0), 24);
    const double err = std::fabs(rg1::core::fog_exp2_neg(x) - exact);
    worst = std::max(worst, err - exact * std::ldexp(1.0, -20));
    ASSERT_LE(err, 2.0 + exact * std::ldexp(1.0, -20)) << x;
  }
  EXPECT_LE(worst, 2.0);
  EXPECT_EQ(rg1::core::fog_exp2_neg(0), 1u << 24);
  EXPECT_EQ(rg1::core::fog_exp2_neg(1u << 16), 1u << 23);
}

TEST(FogCore, RatioIsTheFlooredQuotientClamped) {
  using rg1::core::fog_ratio;
  EXPECT_EQ(fog_ratio(kQOne / 2, kQOne), 1u << 23);
  EXPECT_EQ(fog_ratio(kQOne, kQOne), 1u << 24);
  EXPECT_EQ(fog_ratio(kQOne + 5, kQOne), 1u << 24);
  EXPECT_EQ(fog_ratio(kQOne - 1, kQOne), (1u << 24) - 1);
  EXPECT_EQ(fog_ratio(0, kQOne), 0u);
  EXPECT_EQ(fog_ratio(-7, kQOne), 0u);
  EXPECT_EQ(fog_ratio(5, 0), 0u);
  EXPECT_EQ(fog_ratio(5, -3), 0u);
  EXPECT_EQ(fog_ratio(1, 3), 5592405u);  // floor(2^24 / 3)
  EXPECT_EQ(fog_ratio(INT64_MAX - 1, INT64_MAX), (1u << 24) - 1);
}

// The span loops' ratio (one binary64 division and a correction) against the 128-bit division,
// on random operands of every magnitude and on quotients within a few units of an integer, where
// the rounded binary64 quotient lands on the integer above.
TEST(FogCore, RatioFastPathMatchesTheDivision) {
  using rg1::core::fog_ratio;
  using rg1::core::fog_ratio_fast;
  std::mt19937_64 rng(0xf06ab);
  const int64_t edges[] = {INT64_MIN, -1, 0, 1, 2, (int64_t{1} << 40) - 1, int64_t{1} << 40, (int64_t{1} << 40) + 1,
                           (int64_t{1} << 53) - 1, int64_t{1} << 53, INT64_MAX - 1, INT64_MAX};
  for (int64_t a : edges)
    for (int64_t b : edges) ASSERT_EQ(fog_ratio_fast(a, b), fog_ratio(a, b)) << a << " / " << b;
  int near_integer = 0;
  for (int c = 0; c < 400000; ++c) {
    const int bits = 1 + static_cast<int>(rng() % 56);
    const int64_t q = 1 + static_cast<int64_t>(rng() >> (64 - bits));
    int64_t dq;
    if (c % 2 == 0) {
      dq = static_cast<int64_t>(rng() % static_cast<uint64_t>(q + 2)) - 1;
    } else {
      // dq·2^24 = k·q + e with e a few units off 0: the quotient sits just below or above k.
      const uint64_t k = rng() % (1u << 24);
      const int64_t e = static_cast<int64_t>(rng() % 7) - 3;
      const rg1::core::i128 n = static_cast<rg1::core::i128>(k) * q + e;
      dq = static_cast<int64_t>(n >> 24);
    }
    const uint32_t exact = fog_ratio(dq, q);
    ASSERT_EQ(fog_ratio_fast(dq, q), exact) << dq << " / " << q;
    // The cases the correction is for: the rounded quotient's floor is one too many.
    if (dq > 0 && dq < q && q < (int64_t{1} << 53))
      near_integer += static_cast<uint64_t>(static_cast<double>(dq) * 16777216.0 / static_cast<double>(q)) != exact;
  }
  EXPECT_GT(near_integer, 100);  // the directed half reached them
}

TEST(FogCore, PerVertexRoundsThePlane) {
  using rg1::core::fog_f9_vertex;
  EXPECT_EQ(fog_f9_vertex(0), 0u);
  EXPECT_EQ(fog_f9_vertex((1 << 23) - 1), 0u);
  EXPECT_EQ(fog_f9_vertex(1 << 23), 1u);
  EXPECT_EQ(fog_f9_vertex(int64_t{256} << 24), 256u);
  EXPECT_EQ(fog_f9_vertex(int64_t{300} << 24), 256u);
  EXPECT_EQ(fog_f9_vertex(-(int64_t{1} << 30)), 0u);
  const FogCoeffs c = fog_coeffs(FogKind::Exp2, false, 0, 1, 1, 5);
  EXPECT_EQ(c.func, FogFunc::Vertex);
  EXPECT_EQ(fog_f9(c, int64_t{100} << 24, 0), 100u);
}

TEST(FogCore, CoefficientsAtTheEdges) {
  EXPECT_EQ(fog_coeffs(FogKind::Off, true, 0, 1, 1, 5).func, FogFunc::Off);
  EXPECT_EQ(fog_f9(fog_coeffs(FogKind::Off, true, 0, 1, 1, 5), kQOne, kQOne), 0u);
  // Density negative or NaN is no fog; 10^6 is full fog at any d > 0 the ratio resolves.
  for (const float rho : {-1.0f, std::nanf(""), 0.0f}) {
    for (const FogKind k : {FogKind::Exp, FogKind::Exp2}) {
      const FogCoeffs c = fog_coeffs(k, true, 0, 1, rho, 10);
      EXPECT_EQ(c.a, 0) << rho;
      EXPECT_EQ(fog_f9(c, kQOne, kQOne), 0u) << rho;
    }
  }
  const FogCoeffs dense = fog_coeffs(FogKind::Exp2, true, 0, 1, 1e6f, 100);
  EXPECT_EQ(dense.a, rg1::core::kFogKMax);
  EXPECT_EQ(fog_f9(dense, kQOne >> 20, kQOne), 256u);
  EXPECT_EQ(fog_f9(dense, 0, kQOne), 0u);
  // start == end: a step at d = start, i.e. r = start / d_max, including d_max = 0 (d = 0).
  const FogCoeffs step = fog_coeffs(FogKind::Linear, true, 5, 5, 1, 10);
  EXPECT_EQ(step.func, FogFunc::Step);
  EXPECT_EQ(fog_f9(step, kQOne / 2, kQOne), 256u);
  EXPECT_EQ(fog_f9(step, kQOne / 2 - (1 << 16), kQOne), 0u);
  EXPECT_EQ(fog_f9(fog_coeffs(FogKind::Linear, true, 0, 0, 1, 0), 0, kQOne), 256u);
  EXPECT_EQ(fog_f9(fog_coeffs(FogKind::Linear, true, 1, 1, 1, 0), 0, kQOne), 0u);
  EXPECT_EQ(fog_f9(fog_coeffs(FogKind::Linear, true, -1, -1, 1, 0), 0, kQOne), 256u);
  EXPECT_EQ(fog_f9(fog_coeffs(FogKind::Linear, true, 20, 20, 1, 10), kQOne, kQOne), 0u);  // never
  // start > end: a falling ramp.
  const FogCoeffs fall = fog_coeffs(FogKind::Linear, true, 30, 2, 1, 40);
  EXPECT_EQ(fog_f9(fall, 0, kQOne), 256u);
  EXPECT_EQ(fog_f9(fall, kQOne, kQOne), 0u);
  EXPECT_EQ(fog_f9(fall, kQOne / 5, kQOne), static_cast<uint32_t>(reference_f9(FogKind::Linear, 30, 2, 1, 8)));
  // A ramp steeper than G holds keeps its place: 15 to 15.00001 within d_max 30.
  const FogCoeffs steep = fog_coeffs(FogKind::Linear, true, 15, 15.00001f, 1, 30);
  EXPECT_EQ(steep.g, rg1::core::kFogLinearGMax);
  EXPECT_EQ(fog_f9(steep, kQOne / 2 - (kQOne >> 16), kQOne), 0u);
  EXPECT_EQ(fog_f9(steep, kQOne / 2 + (kQOne >> 16), kQOne), 256u);
  // A start far before the object with a long ramp: f0 is kept, not a clamped crossing.
  const FogCoeffs far = fog_coeffs(FogKind::Linear, true, -1000, 1000, 1, 1);
  EXPECT_EQ(fog_f9(far, kQOne / 2, kQOne), 128u);
  // d_max = 0: d = 0 everywhere.
  EXPECT_EQ(fog_f9(fog_coeffs(FogKind::Linear, true, -10, 10, 1, 0), 0, kQOne), 128u);
  EXPECT_EQ(fog_f9(fog_coeffs(FogKind::Exp, true, 0, 1, 5, 0), kQOne, kQOne), 0u);
}

// Random triangles with ramps no shorter than 1 % of d_max: the fixed point gives the double
// formula's f9, or one step off where the formula lies within the ratio's and the table's error
// of a rounding boundary.
TEST(FogCore, MatchesTheDoubleFormula) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(0, 1);
  const FogKind kinds[] = {FogKind::Linear, FogKind::Exp, FogKind::Exp2};
  uint64_t total = 0, off_by_one = 0;
  for (int t = 0; t < 3000; ++t) {
    const FogKind kind = kinds[t % 3];
    const float dmax = static_cast<float>(0.3 + 100 * u(rng));
    float start = static_cast<float>(dmax * (1.5 * u(rng) - 0.25)), end = static_cast<float>(dmax * (1.5 * u(rng) - 0.25));
    if (std::fabs(end - start) < 0.01f * dmax) end = start + 0.01f * dmax;
    const float density = static_cast<float>(std::exp(-3 + 5 * u(rng)) / dmax);
    const FogCoeffs c = fog_coeffs(kind, true, start, end, density, dmax);
    for (int i = 0; i < 200; ++i) {
      const int64_t q = 1 + static_cast<int64_t>(u(rng) * static_cast<double>(kQOne));
      const int64_t dq = static_cast<int64_t>(u(rng) * static_cast<double>(q));
      const double d = static_cast<double>(dmax) * static_cast<double>(dq) / static_cast<double>(q);
      const int want = reference_f9(kind, start, end, density, d);
      const int got = static_cast<int>(fog_f9(c, dq, q));
      ASSERT_LE(std::abs(got - want), 1) << "kind " << static_cast<int>(kind) << " d " << d << " of " << dmax;
      off_by_one += got != want;
      ++total;
    }
  }
  EXPECT_LT(static_cast<double>(off_by_one), 0.005 * static_cast<double>(total)) << off_by_one << " of " << total;
  std::printf("fog fixed point vs double: %llu of %llu samples one step off\n",
              static_cast<unsigned long long>(off_by_one), static_cast<unsigned long long>(total));
}

}  // namespace
