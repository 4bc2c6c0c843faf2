// Cement: a thick liquid that sinks in water and sets into concrete, which never moves.
#include <gtest/gtest.h>

#include "grid.h"

namespace sandfall::test {

TEST(Cement, SetsIntoConcreteOnceAtRest) {
  World w = Empty(60, 40);
  Walls(w);
  Fill(w, 20, 5, 39, 20, "cement");
  w.Step(120);
  EXPECT_GT(Count(w, "cement"), 300) << "still wet while it flows";
  w.Step(1200);
  EXPECT_EQ(Count(w, "cement"), 0);
  EXPECT_EQ(Count(w, "concrete"), 20 * 16);
}

TEST(Cement, ConcreteNeverMoves) {
  World w = Empty(40, 40);
  Walls(w);
  Fill(w, 10, 5, 29, 10, "concrete");  // in mid-air
  Fill(w, 10, 0, 29, 4, "sand");       // with sand on top
  const std::vector<std::string> before = ToGrid(w);
  w.Step(300);
  std::vector<std::string> after = ToGrid(w);
  for (int y = 5; y <= 10; ++y)
    EXPECT_EQ(after[static_cast<size_t>(y)], before[static_cast<size_t>(y)]);
}

TEST(Cement, FlowsAsAThickLiquidAndSinksInWater) {
  World w = Empty(80, 80);
  Walls(w);
  Fill(w, 1, 40, 78, 78, "water");
  Fill(w, 30, 10, 49, 25, "cement");
  w.Step(1500);
  const int concrete = Id("concrete");
  int64_t low = 0, total = 0;
  for (int y = 0; y < 80; ++y)
    for (int x = 0; x < 80; ++x)
      if (w.At(x, y).material == concrete || w.At(x, y).material == Id("cement")) {
        ++total;
        if (y > 60) ++low;
      }
  EXPECT_EQ(total, 20 * 16);
  EXPECT_GT(low, total * 9 / 10) << "it sank to the bottom of the tank";
  EXPECT_EQ(Count(w, "cement"), 0) << "and set there";
}

/// The puddle a lump of cement poured on a floor makes: its width at the floor and its
/// height, over the columns holding at least two cells of cement or concrete (the body, not
/// a lone splash).
struct Puddle {
  int width = 0, height = 0;
};
Puddle Measure(const World& w) {
  Puddle p;
  const int cement = Id("cement"), concrete = Id("concrete");
  for (int x = 1; x < w.Width() - 1; ++x) {
    int n = 0;
    for (int y = 0; y < w.Height() - 1; ++y) {
      const int m = w.At(x, y).material;
      n += m == cement || m == concrete;
    }
    if (n < 2) continue;
    ++p.width;
    p.height = std::max(p.height, n);
  }
  return p;
}

TEST(Cement, CementSpreadsBeforeItSets) {
  // A 40 x 40 lump poured on a floor slumps and spreads into a low puddle while it is wet, and
  // sets only once it has lain still for a few seconds: not a dome with concrete inside.
  World w = Empty(500, 100);
  Walls(w);
  Fill(w, 230, 20, 269, 59, "cement");
  w.Step(180);  // 3 s
  EXPECT_EQ(Count(w, "concrete"), 0) << "still wet after 3 s";
  const Puddle wet = Measure(w);
  EXPECT_GT(wet.width, 4 * wet.height) << wet.width << " x " << wet.height;
  int steps = 180;
  for (; steps < 6000 && Count(w, "cement") > 0; steps += 60) w.Step(60);
  EXPECT_LE(steps, 1800) << "set within 30 s";
  EXPECT_EQ(Count(w, "concrete"), 40 * 40);
  const Puddle set = Measure(w);
  EXPECT_GT(set.width, 8 * set.height) << set.width << " x " << set.height;
  EXPECT_LT(set.width, 400) << "a puddle, not a film over the whole floor";
}

TEST(Cement, SpreadsSlowerAndStandsThickerThanWater) {
  // The same column of each, let go on a floor: water runs out to the walls in a film, while
  // cement, thick, spreads slower and comes to rest in a puddle several cells deep.
  auto spread = [](const std::string& m) {
    World w = Empty(300, 60);
    Walls(w);
    Fill(w, 145, 20, 154, 58, m);
    w.Step(120);
    int lo = 300, hi = 0;
    for (int y = 0; y < 60; ++y)
      for (int x = 1; x < 299; ++x)
        if (w.At(x, y).material == Id(m) || w.At(x, y).material == Id("concrete"))
          lo = std::min(lo, x), hi = std::max(hi, x);
    w.Step(1200);
    int deepest = 0;
    for (int x = 1; x < 299; ++x) {
      int n = 0;
      for (int y = 0; y < 59; ++y)
        n += w.At(x, y).material == Id(m) || w.At(x, y).material == Id("concrete");
      deepest = std::max(deepest, n);
    }
    return std::pair{hi - lo, deepest};
  };
  const auto [cement_width, cement_depth] = spread("cement");
  const auto [water_width, water_depth] = spread("water");
  EXPECT_LT(cement_width * 4, water_width * 3) << "after 2 s";
  EXPECT_GE(cement_depth, 2 * water_depth) << "at rest";
}

}  // namespace sandfall::test
