// The air field on its own: pressure pulses, wind, walls, closed boxes and sleeping.
#include "air.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace sandfall::detail {
namespace {

/// A field for a world of (air cells x 4) cells a side.
Air Field(int air_w, int air_h) {
  return Air(air_w * kAirCell, air_h * kAirCell);
}

/// Blocks the outline of the rectangle (inclusive), one air cell thick.
void Box(Air& air, int x0, int y0, int x1, int y1) {
  for (int x = x0; x <= x1; ++x) air.SetBlocked(x, y0, true), air.SetBlocked(x, y1, true);
  for (int y = y0; y <= y1; ++y) air.SetBlocked(x0, y, true), air.SetBlocked(x1, y, true);
}

/// Sum of the pressures in the rectangle (inclusive).
double Total(const Air& air, int x0, int y0, int x1, int y1) {
  double sum = 0.0;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) sum += air.Pressure(x, y);
  return sum;
}

/// Largest |pressure| or |wind| in the rectangle (inclusive).
float Largest(const Air& air, int x0, int y0, int x1, int y1) {
  float most = 0.0f;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      most = std::max({most, std::abs(air.Pressure(x, y)), std::abs(air.FaceWindX(x, y)),
                       std::abs(air.FaceWindY(x, y))});
  return most;
}

/// A round pulse of pressure around (x, y): `peak` at the centre, half on its sides, a quarter
/// at its corners.
void Pulse(Air& air, int x, int y, float peak) {
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      air.AddPressure(x + dx, y + dy,
                      peak / static_cast<float>((1 << std::abs(dx)) << std::abs(dy)));
}

/// The highest pressure along a ray from (x, y), and how far out it is.
struct Crest {
  int at = 0;
  float pressure = 0.0f;
};
Crest CrestOf(const Air& air, int x, int y, int dx, int dy) {
  Crest c;
  for (int d = 1;
       x + d * dx >= 0 && x + d * dx < air.Width() && y + d * dy >= 0 && y + d * dy < air.Height();
       ++d) {
    const float p = air.Pressure(x + d * dx, y + d * dy);
    if (p > c.pressure) c = {d, p};
  }
  return c;
}

}  // namespace

TEST(Air, IsOneAirCellPerFourByFourWorldCells) {
  Air air(600, 601);
  EXPECT_EQ(air.Width(), 150);
  EXPECT_EQ(air.Height(), 151) << "a part-covered row of world cells still has air";
}

TEST(Air, APressurePulseSpreadsOutwardAndDecays) {
  Air air = Field(64, 64);
  Pulse(air, 32, 32, 40.0f);
  air.Step();
  // Wind blows out of the pulse on every side.
  EXPECT_GT(air.WindX(33, 32), 0.0f);
  EXPECT_LT(air.WindX(31, 32), 0.0f);
  EXPECT_GT(air.WindY(32, 33), 0.0f);
  EXPECT_LT(air.WindY(32, 31), 0.0f);
  EXPECT_EQ(air.Pressure(32, 40), 0.0f) << "not there yet";
  for (int i = 1; i < 20; ++i) air.Step();
  EXPECT_LT(std::abs(air.Pressure(32, 32)), 2.0f) << "the centre has let its air go";
  // The front is a ring: as far out and as strong one way as the others.
  const Crest right = CrestOf(air, 32, 32, 1, 0);
  EXPECT_GE(right.at, 6);
  EXPECT_LE(right.at, 12);
  EXPECT_GT(right.pressure, 0.5f);
  for (auto [dx, dy] : {std::pair{-1, 0}, {0, 1}, {0, -1}}) {
    const Crest other = CrestOf(air, 32, 32, dx, dy);
    EXPECT_EQ(other.at, right.at) << dx << "," << dy;
    EXPECT_NEAR(other.pressure, right.pressure, 1e-3f) << dx << "," << dy;
  }
  for (int i = 0; i < 20; ++i) air.Step();
  const Crest later = CrestOf(air, 32, 32, 1, 0);
  EXPECT_GT(later.at, right.at + 4) << "further out";
  EXPECT_LT(later.pressure, right.pressure) << "and weaker";
  for (int i = 0; i < 600; ++i) air.Step();
  EXPECT_LT(Largest(air, 0, 0, 63, 63), 0.05f) << "spread thin and faded";
  for (int i = 0; i < 2000 && !air.Still(); ++i) air.Step();
  EXPECT_TRUE(air.Still()) << "and in the end the air is still, asleep";
  EXPECT_EQ(Largest(air, 0, 0, 63, 63), 0.0f);
}

TEST(Air, WindBlowsFromHighPressureToLow) {
  Air air = Field(32, 32);
  for (int y = 0; y < 32; ++y) air.AddPressure(4, y, 50.0f);
  for (int i = 0; i < 10; ++i) air.Step();
  EXPECT_GT(air.WindX(10, 16), 0.1f) << "towards the low pressure on the right";
  EXPECT_NEAR(air.WindY(10, 16), 0.0f, 1e-3f) << "a plane front blows straight";
}

TEST(Air, AirDoesNotPassWalls) {
  Air air = Field(64, 32);
  for (int y = 0; y < 32; ++y) air.SetBlocked(40, y, true);
  Pulse(air, 20, 16, 100.0f);
  air.AddWind(38, 16, 10.0f, 0.0f);  // blowing straight at the wall, too
  float in_front = 0.0f;
  for (int i = 0; i < 300; ++i) {
    air.Step();
    ASSERT_EQ(Largest(air, 40, 0, 63, 31), 0.0f) << "on or behind the wall, step " << i;
    in_front = std::max(in_front, Largest(air, 30, 0, 39, 31));
  }
  EXPECT_GT(in_front, 1.0f) << "the air in front of it was stirred";
}

TEST(Air, AClosedBoxsRaisedPressureEvensOutInsideItAndStaysIn) {
  Air air = Field(64, 64);
  Box(air, 20, 20, 40, 40);
  for (int y = 22; y <= 24; ++y)
    for (int x = 22; x <= 24; ++x) air.AddPressure(x, y, 100.0f);  // one corner, 900 in all
  for (int i = 0; i < 600; ++i) {
    air.Step();
    ASSERT_EQ(Largest(air, 0, 0, 63, 19), 0.0f) << "outside, step " << i;
    ASSERT_EQ(Largest(air, 0, 41, 63, 63), 0.0f) << "outside, step " << i;
    ASSERT_EQ(Largest(air, 0, 0, 19, 63), 0.0f) << "outside, step " << i;
    ASSERT_EQ(Largest(air, 41, 0, 63, 63), 0.0f) << "outside, step " << i;
  }
  const double inside = Total(air, 21, 21, 39, 39);
  EXPECT_GT(inside, 900.0 * 0.5) << "only the small losses take it";
  EXPECT_LT(inside, 900.0);
  const double mean = inside / (19.0 * 19.0);
  for (int y = 21; y <= 39; ++y)
    for (int x = 21; x <= 39; ++x)
      ASSERT_NEAR(air.Pressure(x, y), mean, 0.1 * mean) << "even at " << x << "," << y;
  EXPECT_FALSE(air.Still()) << "the raised pressure is kept, awake";
}

TEST(Air, StillAirStaysExactlyStill) {
  Air air = Field(64, 48);
  Box(air, 5, 5, 30, 30);
  for (int i = 0; i < 500; ++i) air.Step();
  EXPECT_TRUE(air.Still());
  EXPECT_EQ(air.ChunksUpdated(), 0) << "and costs nothing";
  for (float value : air.State()) ASSERT_EQ(value, 0.0f);
  // Also when every chunk is updated.
  for (int i = 0; i < 50; ++i) air.Step(false);
  for (float value : air.State()) ASSERT_EQ(value, 0.0f);
}

TEST(Air, ABlowLeavesDistantChunksAsleep) {
  Air air = Field(96, 96);
  air.AddPressure(8, 8, 30.0f);
  air.Step();
  EXPECT_LE(air.ChunksUpdated(), 4) << "its chunk and the neighbours, of 36";
}

TEST(Air, SleepingChangesNothing) {
  auto stir = [](Air& air, int step) {
    if (step == 0) air.AddPressure(10, 10, 120.0f);
    if (step == 40) air.AddPressure(70, 50, -60.0f);
    if (step < 200) air.AddWind(50, 20, 3.0f, -1.0f);
  };
  Air asleep = Field(80, 64), awake = Field(80, 64);
  Box(asleep, 30, 30, 60, 60), Box(awake, 30, 30, 60, 60);
  asleep.AddPressure(45, 45, 40.0f), awake.AddPressure(45, 45, 40.0f);
  int skipped = 0;
  for (int step = 0; step < 800; ++step) {
    stir(asleep, step), stir(awake, step);
    asleep.Step(true), awake.Step(false);
    skipped += awake.ChunksUpdated() - asleep.ChunksUpdated();
    ASSERT_EQ(asleep.State(), awake.State()) << "step " << step;
  }
  EXPECT_GT(skipped, 0) << "some chunks slept";
}

TEST(Air, StateRoundTripsAndGoesOnTheSame) {
  Air a = Field(40, 40);
  a.SetBlocked(20, 20, true);
  a.AddPressure(10, 10, 80.0f);
  for (int i = 0; i < 30; ++i) a.Step();
  Air b = Field(40, 40);
  b.SetBlocked(20, 20, true);
  ASSERT_TRUE(b.Restore(a.State()));
  for (int i = 0; i < 30; ++i) a.Step(), b.Step();
  EXPECT_EQ(a.State(), b.State());
  EXPECT_FALSE(b.Restore(std::vector<float>(7, 0.0f))) << "a wrong size is refused";
  std::vector<float> bad = a.State();
  bad[3] = std::nanf("");
  EXPECT_FALSE(b.Restore(bad)) << "so is a value that is not a number";
}

TEST(Air, ADrivenCellBlowsTheAirDownstream) {
  Air air = Field(64, 32);
  air.SetDrive(10, 16, 2.0f, 0.0f);
  for (int i = 0; i < 200; ++i) air.Step();
  EXPECT_GT(air.WindX(10, 16), 1.0f) << "at the fan";
  EXPECT_GT(air.WindX(20, 16), 0.1f) << "downstream";
  EXPECT_GT(air.WindX(20, 16), std::abs(air.WindY(20, 16)));
  air.SetDrive(10, 16, 0.0f, 0.0f);
  for (int i = 0; i < 3000 && !air.Still(); ++i) air.Step();
  EXPECT_TRUE(air.Still()) << "switched off, the air comes to rest";
}

TEST(Air, GainsAddUpTheSameInAnyOrder) {
  Air a = Field(16, 16), b = Field(16, 16);
  const float amounts[] = {0.3f, 1.7f, -0.25f, 12.5f, 0.001f};
  for (float g : amounts) a.Gain(5, 5, g, g, -g);
  for (int i = 4; i >= 0; --i) b.Gain(5, 5, amounts[i], amounts[i], -amounts[i]);
  a.Step(), b.Step();
  EXPECT_EQ(a.State(), b.State());
  EXPECT_GT(Total(a, 0, 0, 15, 15), 10.0) << "the gains arrived";
}

TEST(Air, PressureAndWindStayWithinTheirLimits) {
  Air air = Field(16, 16);
  for (int i = 0; i < 20; ++i) air.AddPressure(8, 8, 100.0f);
  EXPECT_EQ(air.Pressure(8, 8), kAirMaxPressure);
  for (int i = 0; i < 200; ++i) {
    air.AddWind(3, 3, 100.0f, 100.0f);
    air.Step();
    ASSERT_LE(Largest(air, 0, 0, 15, 15), kAirMaxPressure);
  }
}

}  // namespace sandfall::detail
