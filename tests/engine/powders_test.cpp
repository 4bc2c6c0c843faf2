// Powders: falling, sliding, piling, sinking; walls hold them.
#include <gtest/gtest.h>

#include <cmath>

#include "grid.h"

namespace sandfall::test {
namespace {

/// Height of the topmost cell of `id` in column x (0 if none).
int Top(const World& w, int x, int id) {
  for (int y = 0; y < w.Height(); ++y)
    if (w.At(x, y).material == id) return w.Height() - y;
  return 0;
}

/// Height of the unbroken column of `id` that stands on the floor (row h - 2) in column x: a
/// pile's surface, whatever falls above it.
int Standing(const World& w, int x, int id) {
  int y = w.Height() - 2;
  while (y > 0 && w.At(x, y).material == id) --y;
  return w.Height() - 2 - y;
}

/// Slope angle in degrees of one flank of a pile, fitted between `lo` and `hi` of its height
/// (20 % and 80 % unless said).
double FlankAngle(const World& w, int id, int peak_x, int side, double lo = 0.2, double hi = 0.8,
                  int (*top)(const World&, int, int) = Top) {
  const int peak = top(w, peak_x, id);
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (int x = peak_x; x > 0 && x < w.Width() - 1; x += side) {
    const int h = top(w, x, id);
    if (h < lo * peak || h > hi * peak) continue;
    const double d = std::abs(x - peak_x);
    sx += d, sy += h, sxx += d * d, sxy += d * h, ++n;
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  return std::atan(-slope) * 180.0 / M_PI;
}

}  // namespace

TEST(Powders, SandFallsStraightDown) {
  World w = FromGrid({
      "#...#",
      "#.s.#",
      "#...#",
      "#...#",
      "#####",
  });
  w.Step();
  EXPECT_EQ(Show(ToGrid(w)), Show({"#...#", "#...#", "#.s.#", "#...#", "#####"}));
  w.Step(5);
  EXPECT_EQ(ToGrid(w)[3], "#.s.#");
}

TEST(Powders, SandSlidesToTheOnlyFreeDiagonal) {
  World w = FromGrid({
      "#.s.#",
      "#.s##",
      "#####",
  });
  w.Step(10);
  EXPECT_EQ(Show(ToGrid(w)), Show({"#...#", "#ss##", "#####"}));
}

TEST(Powders, SandNeverSqueezesBetweenWallsMeetingAtACorner) {
  World w = FromGrid({
      "#....",
      "##s#.",
      "#.#..",
      "#....",
      "#####",
  });
  w.Step(50);
  EXPECT_EQ(w.At(2, 1).material, Id("sand")) << Show(ToGrid(w));
}

TEST(Powders, NothingPassesThroughAWall) {
  World w = Empty(120, 120);
  Walls(w);
  Fill(w, 1, 60, 118, 61, "wall");  // a floor across the middle
  for (int i = 0; i < 40; ++i)
    Fill(w, 20 + i, 59 - i, 20 + i, 59 - i, "wall");  // a 1-cell diagonal
  Fill(w, 10, 2, 110, 40, "sand");
  Fill(w, 40, 41, 100, 50, "water");
  w.Step(600);
  for (int y = 62; y < 119; ++y)
    for (int x = 1; x < 119; ++x) ASSERT_EQ(w.At(x, y).material, 0) << "at " << x << "," << y;
}

TEST(Powders, SandPilesAtAPlausibleSymmetricAngle) {
  World w = Empty(301, 200);
  Walls(w);
  const int sand = Id("sand");
  for (int s = 0; s < 4000; ++s) {
    if (s < 2400) {
      w.Set(150, 5, sand);
      w.Set(149, 5, sand);
    }
    w.Step();
  }
  int peak_x = 1;
  for (int x = 1; x < 300; ++x)
    if (Top(w, x, sand) > Top(w, peak_x, sand)) peak_x = x;
  const double left = FlankAngle(w, sand, peak_x, -1), right = FlankAngle(w, sand, peak_x, 1);
  EXPECT_GE(left, 30.0);
  EXPECT_LE(left, 45.0);
  EXPECT_GE(right, 30.0);
  EXPECT_LE(right, 45.0);
  EXPECT_NEAR(left, right, 4.0);
  EXPECT_NEAR(peak_x, 150, 4);
}

TEST(Powders, PouredSandMakesAConeWhileItGrows) {
  // Poured from one point high up, as a player holding the brush still: grains land on the top
  // of the pile and roll down its flanks, so the pile is a cone at the angle of repose at every
  // moment of the pour, steep nowhere, not a spire that slumps once the pour stops.
  World w = Empty(301, 260);
  Walls(w);
  const int sand = Id("sand");
  for (int s = 1; s <= 1800; ++s) {
    w.Set(150, 5, sand);
    w.Set(149, 5, sand);
    w.Step();
    if (s % 600 != 0) continue;
    int peak_x = 1;
    for (int x = 1; x < 300; ++x)
      if (Standing(w, x, sand) > Standing(w, peak_x, sand)) peak_x = x;
    for (int side : {-1, 1}) {
      const double flank = FlankAngle(w, sand, peak_x, side, 0.2, 0.8, Standing);
      const double top = FlankAngle(w, sand, peak_x, side, 0.5, 0.97, Standing);
      EXPECT_GE(flank, 28.0) << "step " << s << ", side " << side;
      EXPECT_LE(flank, 45.0) << "step " << s << ", side " << side;
      EXPECT_LE(top, 46.0) << "the top is no spire: step " << s << ", side " << side;
    }
    EXPECT_NEAR(peak_x, 150, 4) << "step " << s;
  }
}

TEST(Powders, APouredStreamFallsAtFreeFallSpeed) {
  // Grains poured in a stream, as from a brush held still, fall on behind the grains ahead of
  // them rather than stopping: once the pour stops, the last of the stream reaches the ground
  // about as soon as a single grain dropped from there would, and no column of sand is left
  // standing in the air.
  auto last_landing = [](bool stream) {
    World w = Empty(41, 300);
    Walls(w);
    const int sand = Id("sand");
    Brush brush;
    brush.radius = 2;
    brush.density = 0.5f;
    for (int s = 0; s < 400; ++s) {
      if (stream && s < 200) w.Paint(20, 4, sand, brush);
      if (!stream && s == 199) w.Set(20, 4, sand);
      w.Step();
      if (s < 200) continue;
      bool airborne = false;
      for (int y = 1; y < 298 && !airborne; ++y)
        for (int x = 1; x < 40 && !airborne; ++x)
          airborne = w.At(x, y).material == sand && w.At(x, y + 1).material == 0;
      if (!airborne) return s - 199;
    }
    return 1000;
  };
  const int alone = last_landing(false);
  EXPECT_GT(alone, 30);
  EXPECT_LE(last_landing(true), alone + 10);
}

TEST(Powders, StonePilesSteeperThanSand) {
  auto angle = [](const std::string& name) {
    World w = Empty(301, 200);
    Walls(w);
    const int id = Id(name);
    for (int s = 0; s < 4000; ++s) {
      if (s < 2400) w.Set(150, 5, id), w.Set(149, 5, id);
      w.Step();
    }
    return (FlankAngle(w, id, 149, -1) + FlankAngle(w, id, 150, 1)) / 2;
  };
  EXPECT_GT(angle("stone"), angle("sand") + 3.0);
}

TEST(Powders, SandSinksThroughWater) {
  World w = Empty(40, 80);
  Walls(w);
  Fill(w, 1, 40, 38, 78, "water");
  Fill(w, 1, 20, 38, 25, "sand");
  w.Step(900);
  // All of it ends on the floor (6 rows, 73..78), with no water left in its lower rows. The
  // grains that touch the water have soaked it up, a third of a cell of water for each.
  const int sand = Id("sand"), wet = Id("wet_sand"), water = Id("water");
  int lowest_water = 0, highest_sand = 1000;
  for (int y = 0; y < 80; ++y)
    for (int x = 1; x < 39; ++x) {
      const int m = w.At(x, y).material;
      if (m == water) lowest_water = std::max(lowest_water, y);
      if (m == sand || m == wet) highest_sand = std::min(highest_sand, y);
    }
  EXPECT_GE(highest_sand, 70);
  EXPECT_LE(lowest_water, 74);
  const int64_t soaked = Count(w, "wet_sand");
  EXPECT_GE(soaked, 38) << "the top of the sand bed is wet";
  EXPECT_EQ(Count(w, "sand") + soaked, 38 * 6);
  const int64_t used = 38 * 39 - Count(w, "water");
  EXPECT_GT(used, soaked / 5);
  EXPECT_LT(used, soaked / 2);
}

TEST(Powders, SoakingKeepsMostOfALake) {
  // A heap of sand tipped into a lake: the sand sinks, settles and soaks, and each cell of water
  // wets about three grains, so the lake keeps most of its water and the cells add up to what a
  // player would expect, sand and water packed together.
  World w = Empty(300, 200);
  Walls(w);
  Fill(w, 1, 120, 298, 198, "water");
  Fill(w, 100, 10, 199, 69, "sand");
  const int64_t water = Count(w, "water"), sand = Count(w, "sand");
  w.Step(600);
  const int64_t wet = Count(w, "wet_sand");
  EXPECT_EQ(Count(w, "sand") + wet, sand) << "every grain is still there";
  EXPECT_GT(wet, sand / 2) << "most of it soaked";
  const int64_t used = water - Count(w, "water");
  EXPECT_NEAR(static_cast<double>(used), wet / 3.0, wet / 12.0) << "a cell of water, three grains";
  EXPECT_GT(Count(w, "water"), water * 4 / 5) << "the lake keeps most of its water";
}

TEST(Powders, SinkingInWaterIsNotInstant) {
  World w = Empty(3, 60);
  Fill(w, 0, 10, 2, 59, "water");
  Fill(w, 1, 9, 1, 9, "sand");
  w.Step(20);
  int y = 0;
  for (; y < 60; ++y)
    if (w.At(1, y).material == Id("sand")) break;
  EXPECT_GT(y, 11);  // it sank
  EXPECT_LT(y, 29);  // but slower than a cell per step
}

}  // namespace sandfall::test
