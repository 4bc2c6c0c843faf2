// Liquids: falling, spreading, levelling, coming to rest, floating and sinking.
#include <gtest/gtest.h>

#include <algorithm>

#include "grid.h"

namespace sandfall::test {
namespace {

/// Height of the topmost cell of `material` in each column x0..x1 (0 where there is none).
std::vector<int> Surface(const World& w, int x0, int x1, const std::string& material) {
  const int id = w.Materials().Find(material);
  std::vector<int> heights;
  for (int x = x0; x <= x1; ++x) {
    int h = 0;
    for (int y = 0; y < w.Height(); ++y) {
      if (w.At(x, y).material == id) {
        h = w.Height() - y;
        break;
      }
    }
    heights.push_back(h);
  }
  return heights;
}

int Spread(const std::vector<int>& v) {
  auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return *hi - *lo;
}

}  // namespace

TEST(Liquids, WaterSlidesOffACliff) {
  World w = FromGrid({
      "#..........#",
      "#www.......#",
      "#www.......#",
      "#www.......#",
      "#wwwwwwwwww#",
      "############",
  });
  w.Step(200);
  EXPECT_EQ(ToGrid(w)[1], "#..........#") << Show(ToGrid(w));
  EXPECT_EQ(Count(w, "water"), 19);
}

TEST(Liquids, ReleasedColumnLevelsOutFlat) {
  World w = Empty(240, 120);
  Walls(w);
  Fill(w, 110, 10, 129, 109, "water");  // 20 x 100 = 2000 cells: about 8.5 rows of the tank
  w.Step(600);                          // 10 s
  std::vector<int> surface = Surface(w, 1, 238, "water");
  EXPECT_LE(Spread(surface), 1) << "surface heights differ by " << Spread(surface);
}

TEST(Liquids, WaterAtRestStopsChanging) {
  World w = Empty(240, 120);
  Walls(w);
  Fill(w, 110, 10, 129, 109, "water");
  w.Step(1200);
  const uint64_t before = w.Hash();
  w.Step(60);
  EXPECT_EQ(w.Hash(), before);
  EXPECT_EQ(w.LastStepStats().chunks_awake, 0);
}

TEST(Liquids, APartlyFullTopRowLiesInRunsNotAFringe) {
  // A pool whose top row is not full, once at rest: its cells lie together in runs (of three or
  // more, or against a wall), not a frozen fringe of single cells and pairs; and it sleeps.
  World w = Empty(200, 100);
  Walls(w);
  Fill(w, 1, 40, 198, 98, "water");
  Brush brush;
  brush.radius = 8;
  w.Paint(100, 20, Id("water"), brush);
  w.Step(1800);
  EXPECT_EQ(w.LastStepStats().chunks_awake, 0);
  const int water = Id("water");
  int runs = 0;
  for (int y = 1; y < 99; ++y) {
    if (w.At(100, y + 1).material != water) continue;  // the row above the full ones
    int full = 0;
    for (int x = 1; x < 199; ++x) full += w.At(x, y + 1).material == water;
    if (full < 198) continue;
    for (int x = 1; x < 199;) {
      if (w.At(x, y).material != water) {
        ++x;
        continue;
      }
      int end = x;
      while (end + 1 < 199 && w.At(end + 1, y).material == water) ++end;
      ++runs;
      const bool at_wall = x == 1 || end == 198;
      EXPECT_TRUE(end - x + 1 >= 3 || at_wall) << "a run of " << end - x + 1 << " at x " << x;
      x = end + 1;
    }
    break;
  }
  EXPECT_GT(runs, 0) << "the top row is partly full";
}

}  // namespace sandfall::test

namespace sandfall::test {
namespace {

/// Mean row of a material's cells (larger is lower).
double MeanRow(const World& w, const std::string& material) {
  const int id = w.Materials().Find(material);
  double sum = 0;
  int64_t n = 0;
  for (int y = 0; y < w.Height(); ++y)
    for (int x = 0; x < w.Width(); ++x)
      if (w.At(x, y).material == id) sum += y, ++n;
  return n ? sum / static_cast<double>(n) : -1;
}

/// Cells of `lower` that have a cell of `upper` somewhere below them in their column.
int64_t Inversions(const World& w, const std::string& upper, const std::string& lower) {
  const int u = w.Materials().Find(upper), l = w.Materials().Find(lower);
  int64_t n = 0;
  for (int x = 0; x < w.Width(); ++x) {
    bool upper_below = false;
    for (int y = w.Height() - 1; y >= 0; --y) {
      const int m = w.At(x, y).material;
      if (m == u) upper_below = true;
      if (m == l && upper_below) ++n;
    }
  }
  return n;
}

}  // namespace

TEST(Liquids, OilPouredUnderWaterEndsAboveIt) {
  World w = Empty(80, 80);
  Walls(w);
  Fill(w, 1, 50, 78, 78, "oil");
  Fill(w, 1, 20, 78, 49, "water");
  w.Step(3000);
  EXPECT_LT(MeanRow(w, "oil"), MeanRow(w, "water"));
  // Nearly every oil cell sits above every water cell of its column.
  EXPECT_LT(Inversions(w, "oil", "water"), Count(w, "oil") / 50);
  EXPECT_EQ(Count(w, "oil"), 78 * 29);
  EXPECT_EQ(Count(w, "water"), 78 * 30);
}

TEST(Liquids, WaterPouredOnOilSinksUnderIt) {
  World w = Empty(80, 80);
  Walls(w);
  Fill(w, 1, 50, 78, 78, "oil");
  Fill(w, 30, 5, 50, 20, "water");
  w.Step(2000);
  EXPECT_GT(MeanRow(w, "water"), MeanRow(w, "oil"));
  EXPECT_LT(Inversions(w, "oil", "water"), Count(w, "water") / 50);
}

TEST(Liquids, OilLevelsWithinAFewSecondsALittleSlowerThanWater) {
  // A column of oil let go at one end of a long tank runs out into a level pool within a few
  // seconds, as water does, only a little slower.
  auto slope = [](const std::string& liquid, int steps) {
    World w = Empty(420, 120);
    Walls(w);
    Fill(w, 1, 30, 60, 118, liquid);
    w.Step(steps);
    auto surface = [&](int x) {
      int y = 1;
      while (y < 119 && w.At(x, y).material != Id(liquid)) ++y;
      return 119 - y;
    };
    return std::abs(surface(10) - surface(410));
  };
  EXPECT_LE(slope("oil", 900), 3) << "level after 15 s";
  EXPECT_LT(slope("water", 300), slope("oil", 300)) << "water is the quicker";
  EXPECT_LT(slope("oil", 300), 40) << "but oil is well on its way after 5 s";
}

TEST(Liquids, SpreadNoFurtherThanTheirDispersionInOneStep) {
  // A single drop on a long floor: it may wander, but never jumps further than 6 cells.
  World w = Empty(200, 3);
  Fill(w, 0, 2, 199, 2, "wall");
  Fill(w, 100, 1, 100, 1, "water");
  int last = 100;
  for (int i = 0; i < 150; ++i) {
    w.Step();
    int x = 0;
    while (w.At(x, 1).material != Id("water")) ++x;
    EXPECT_LE(std::abs(x - last), 6) << "step " << i;
    last = x;
  }
}

}  // namespace sandfall::test
