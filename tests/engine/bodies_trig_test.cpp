// Tests for the bodies' own sine, cosine and arctangent: as accurate as the C library's, with
// its symmetries and special values, at any angle a rolling body reaches.
#include "bodies/trig.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace {

using sandfall::trig::Atan2;
using sandfall::trig::Cos;
using sandfall::trig::Sin;

/// How many floats lie between a and b (0 for the same float; +0 and -0 are one apart).
int64_t UlpsApart(float a, float b) {
  auto order = [](float f) {
    const int32_t i = std::bit_cast<int32_t>(f);
    return i < 0 ? -int64_t{i & 0x7fffffff} - 1 : int64_t{i};
  };
  const int64_t d = order(a) - order(b);
  return d < 0 ? -d : d;
}

/// Every `stride`th float from `from` up to `to` (both positive), by their bits.
template <typename F>
void ForFloats(float from, float to, uint32_t stride, F f) {
  for (uint32_t u = std::bit_cast<uint32_t>(from); u <= std::bit_cast<uint32_t>(to); u += stride)
    f(std::bit_cast<float>(u));
}

TEST(Trig, SinAndCosAreWithinAnUlpOfTheLibraryOverEveryTurnOfTheFirstHundred) {
  int64_t worst = 0;
  ForFloats(1e-30f, 700.0f, 523, [&](float x) {
    worst = std::max({worst, UlpsApart(Sin(x), std::sin(x)), UlpsApart(Cos(x), std::cos(x)),
                      UlpsApart(Sin(-x), std::sin(-x)), UlpsApart(Cos(-x), std::cos(-x))});
  });
  EXPECT_LE(worst, 1);
}

TEST(Trig, SinAndCosStayWithinAnUlpAtTheLargeAnglesOfABodyThatRollsForLong) {
  int64_t worst = 0;
  ForFloats(700.0f, std::numeric_limits<float>::max(), 1201, [&](float x) {
    worst = std::max({worst, UlpsApart(Sin(x), std::sin(x)), UlpsApart(Cos(x), std::cos(x))});
  });
  EXPECT_LE(worst, 1);
  // Near multiples of pi/2 the reduction must keep its digits.
  for (float x : {3294198.0f, 1.5707964f, 3.1415927f, 4.712389f, 6.2831855f, 1e22f, 1e38f})
    EXPECT_LE(UlpsApart(Sin(x), std::sin(x)), 1) << x;
}

TEST(Trig, SinSquaredPlusCosSquaredIsOne) {
  ForFloats(1e-3f, 1e6f, 40009, [](float x) {
    const double s = Sin(x), c = Cos(x);
    EXPECT_NEAR(s * s + c * c, 1.0, 3e-7) << x;
  });
}

TEST(Trig, SinIsOddAndCosIsEven) {
  ForFloats(1e-20f, 1e20f, 30011, [](float x) {
    EXPECT_EQ(std::bit_cast<uint32_t>(Sin(-x)), std::bit_cast<uint32_t>(-Sin(x))) << x;
    EXPECT_EQ(std::bit_cast<uint32_t>(Cos(-x)), std::bit_cast<uint32_t>(Cos(x))) << x;
    EXPECT_EQ(std::bit_cast<uint32_t>(Atan2(-x, 1.0f)), std::bit_cast<uint32_t>(-Atan2(x, 1.0f)));
  });
}

TEST(Trig, ZeroGivesExactlyZeroAndOne) {
  EXPECT_EQ(std::bit_cast<uint32_t>(Sin(0.0f)), std::bit_cast<uint32_t>(0.0f));
  EXPECT_EQ(std::bit_cast<uint32_t>(Sin(-0.0f)), std::bit_cast<uint32_t>(-0.0f));
  EXPECT_EQ(Cos(0.0f), 1.0f);
  EXPECT_EQ(Cos(-0.0f), 1.0f);
  EXPECT_EQ(std::bit_cast<uint32_t>(Atan2(0.0f, 1.0f)), std::bit_cast<uint32_t>(0.0f));
  const float tiny = std::numeric_limits<float>::denorm_min();
  EXPECT_EQ(Sin(tiny), tiny);
  EXPECT_EQ(Cos(tiny), 1.0f);
}

TEST(Trig, Atan2IsWithinAnUlpOfTheLibraryAllRoundTheCircle) {
  int64_t worst = 0;
  for (float y = -7.0f; y < 7.0f; y += 0.0173f)
    for (float x = -7.0f; x < 7.0f; x += 0.0191f)
      worst = std::max(worst, UlpsApart(Atan2(y, x), std::atan2(y, x)));
  ForFloats(1e-38f, std::numeric_limits<float>::max(), 99991, [&](float v) {
    worst = std::max({worst, UlpsApart(Atan2(v, 1.5f), std::atan2(v, 1.5f)),
                      UlpsApart(Atan2(1.5f, -v), std::atan2(1.5f, -v)),
                      UlpsApart(Atan2(-v, v * 0.75f), std::atan2(-v, v * 0.75f))});
  });
  EXPECT_LE(worst, 1);
}

TEST(Trig, Atan2FollowsCsRulesForZerosAndInfinities) {
  const float inf = std::numeric_limits<float>::infinity();
  for (float y : {0.0f, -0.0f, 1.0f, -1.0f, inf, -inf})
    for (float x : {0.0f, -0.0f, 1.0f, -1.0f, inf, -inf})
      EXPECT_EQ(std::bit_cast<uint32_t>(Atan2(y, x)), std::bit_cast<uint32_t>(std::atan2(y, x)))
          << "atan2(" << y << ", " << x << ")";
  EXPECT_TRUE(std::isnan(Atan2(std::nanf(""), 1.0f)));
  EXPECT_TRUE(std::isnan(Sin(inf)));
  EXPECT_TRUE(std::isnan(Cos(std::nanf(""))));
}

}  // namespace
