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

}  // namespace sandfall::test
