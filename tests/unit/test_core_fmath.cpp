// FMath: the T&L unit's function units against double-precision references.
#include <cmath>
#include <cstdint>
#include <random>

#include <gtest/gtest.h>

#include "rtl_model/core/fmath.h"

using namespace rg1::core;

namespace {
double rel_err(double got, double want) { return std::fabs(got - want) / std::fabs(want); }
}  // namespace

TEST(FMath, RcpAndRsqrtAreCorrectlyRoundedSteps) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> d(-30.0f, 30.0f);
  for (int i = 0; i < 100000; ++i) {
    const float x = std::ldexp(1.0f + std::fabs(d(rng)) / 30.0f, static_cast<int>(d(rng)));
    // One IEEE division: the double quotient rounded once to float is the same number.
    EXPECT_EQ(f2u(rcp(x)), f2u(static_cast<float>(1.0 / static_cast<double>(x))));
    const float s = static_cast<float>(std::sqrt(static_cast<double>(x)));
    EXPECT_EQ(f2u(rsqrt(x)), f2u(static_cast<float>(1.0 / static_cast<double>(s))));
  }
}

TEST(FMath, Log2OfPowersOfTwoIsExact) {
  for (int e = -149; e <= 127; ++e) EXPECT_EQ(log2_core(std::ldexp(1.0f, e)), static_cast<float>(e)) << e;
}

TEST(FMath, Exp2OfIntegersIsExactIncludingDenormals) {
  for (int n = -149; n <= 127; ++n) EXPECT_EQ(exp2_core(static_cast<float>(n)), std::ldexp(1.0f, n)) << n;
  EXPECT_EQ(exp2_core(128.0f), INFINITY);
  EXPECT_EQ(exp2_core(-151.0f), 0.0f);
  EXPECT_TRUE(std::isnan(exp2_core(NAN)));
}

// float32 pow(x, y) = exp2(y * log2 x) cannot beat the rounding of the product y * log2 x,
// so the bound scales with |y log2 x|: relative error <= 2^-20 * (1 + |y log2 x|).
TEST(FMath, PowRelativeErrorBelowTwoToMinus20) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> base(1e-3, 1.0), expo(0.0, 128.0);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const float x = static_cast<float>(base(rng)), y = static_cast<float>(expo(rng));
    const double want = std::pow(static_cast<double>(x), static_cast<double>(y));
    if (want < 1e-30) continue;  // far below any colour LSB, and near the denormal range
    const double scale = 1.0 + std::fabs(static_cast<double>(y) * std::log2(static_cast<double>(x)));
    worst = std::max(worst, rel_err(pow_core(x, y), want) / scale);
  }
  EXPECT_LT(worst, std::ldexp(1.0, -20)) << "worst relative error " << worst;
}

TEST(FMath, PowSpecialCases) {
  EXPECT_EQ(pow_core(0.0f, 0.0f), 1.0f);  // 0^0 = 1
  EXPECT_EQ(pow_core(NAN, 0.0f), 1.0f);
  EXPECT_EQ(pow_core(0.0f, 5.0f), 0.0f);
  EXPECT_EQ(pow_core(-0.5f, 2.0f), 0.0f);  // no negative bases in lighting: clamped to 0
  EXPECT_EQ(pow_core(NAN, 2.0f), 0.0f);
  EXPECT_EQ(pow_core(0.5f, NAN), 0.0f);
  EXPECT_EQ(pow_core(1.0f, 1e4f), 1.0f);
  EXPECT_EQ(pow_core(0.5f, 1e4f), 0.0f);   // underflows cleanly
  EXPECT_NEAR(pow_core(0.999f, 1e4f), std::pow(0.999, 1e4), 1e-8);
}

TEST(FMath, ExpMatchesLibm) {
  for (float x = -20.0f; x <= 0.0f; x += 0.01f) {
    EXPECT_LT(rel_err(exp_core(x), std::exp(static_cast<double>(x))), std::ldexp(1.0, -20)) << x;
  }
}

TEST(FMath, DenormalsKept) {
  volatile float tiny = 1e-30f;
  const float d = tiny * 1e-10f;  // 1e-40 is denormal in binary32
  EXPECT_GT(d, 0.0f);
  EXPECT_EQ(std::fpclassify(d), FP_SUBNORMAL);
  EXPECT_NEAR(log2_core(d), std::log2(static_cast<double>(d)), 1e-5);
}

TEST(FMath, NanComparisonsClampToTheLowBound) {
  EXPECT_EQ(clamp01(NAN), 0.0f);
  EXPECT_EQ(clamp01(2.0f), 1.0f);
  EXPECT_EQ(clamp01(-1.0f), 0.0f);
  EXPECT_EQ(clamp01(INFINITY), 1.0f);
}

TEST(FMath, InlineFloorMatchesFloorf) {
  // floor_to_i32 against libm's floorf over its whole domain (-2^31, 2^31): directed values
  // (integers, halves, the neighbours of 2^k for every k, signed zeros, denormals) and random bit
  // patterns.
  auto check = [](float x) {
    if (!(x > -2147483648.0f && x < 2147483648.0f)) return;
    ASSERT_EQ(floor_to_i32(x), static_cast<int32_t>(std::floor(x))) << x;
  };
  for (float x : {0.0f, -0.0f, 0.5f, -0.5f, 1.0f, -1.0f, 1e-45f, -1e-45f, 1e-38f, -1e-38f, 2147483520.0f, -2147483520.0f})
    check(x);
  for (int k = -30; k < 31; ++k) {
    const float p = std::ldexp(1.0f, k);
    for (float x : {p, -p, std::nextafter(p, 0.0f), -std::nextafter(p, 0.0f), std::nextafter(p, 1e30f),
                    -std::nextafter(p, 1e30f), p + 0.5f, -p - 0.5f})
      check(x);
  }
  std::mt19937 rng(0xf1002);
  for (int i = 0; i < 2000000; ++i) {
    check(u2f(static_cast<uint32_t>(rng())));
    check(static_cast<float>(static_cast<int32_t>(rng() % 4001) - 2000) / 8.0f);
    if (HasFatalFailure()) return;
  }
}

// pow_core4's lanes against pow_core, bit for bit: every lane mixes lighting's operands (x in
// [0, 1], y in [0, 256]) with random bit patterns, the special cases, the edges of exp2's
// straight range (results near 2^-126 and 2^127) and x next to 1 and to sqrt(2).
TEST(FMath, Pow4MatchesPowCore) {
  std::mt19937 rng(0x90f4);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), expo(0.0f, 256.0f);
  const float directed_x[] = {0.0f, -0.0f, 1.0f, -1.0f, NAN, INFINITY, -INFINITY, 1e-45f, 1e-40f, 1.17549435e-38f,
                              0.5f, 2.0f, 1.41421356f, std::nextafter(1.41421356f, 2.0f),
                              std::nextafter(1.41421356f, 0.0f), std::nextafter(1.0f, 0.0f),
                              std::nextafter(1.0f, 2.0f), 3.4e38f, 0.999f, 1e-3f};
  const float directed_y[] = {0.0f, -0.0f, NAN, 1.0f, 0.5f, 128.0f, 1e4f, -1.0f, -1e4f, INFINITY, -INFINITY,
                              126.0f, 126.5f, 127.0f, 127.5f, 1e-30f};
  auto pick = [&](int kind, bool is_x) -> float {
    switch (kind) {
      case 0: return is_x ? unit(rng) : expo(rng);
      case 1: return u2f(static_cast<uint32_t>(rng()));
      default: return is_x ? directed_x[rng() % std::size(directed_x)] : directed_y[rng() % std::size(directed_y)];
    }
  };
  for (int i = 0; i < 1000000; ++i) {
    float x[4], y[4], got[4];
    for (int j = 0; j < 4; ++j) {
      const int kind = static_cast<int>(rng() % 4);
      if (kind == 3) {  // x = 2^(t / y), so that y * log2 x lands near t, an end of the straight range
        y[j] = 1.0f + expo(rng);
        const float t = (rng() % 2 ? -126.5f : 127.5f) + (unit(rng) - 0.5f) * 0.01f;
        x[j] = static_cast<float>(std::exp2(static_cast<double>(t) / y[j]));
      } else {
        x[j] = pick(kind, true);
        y[j] = pick(kind, false);
      }
    }
    pow_core4(x, y, got);
    for (int j = 0; j < 4; ++j) {
      ASSERT_EQ(f2u(got[j]), f2u(pow_core(x[j], y[j]))) << "x " << x[j] << " y " << y[j] << " lane " << j;
    }
  }
}
