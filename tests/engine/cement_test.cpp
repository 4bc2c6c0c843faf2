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

TEST(Cement, SpreadsLessThanWater) {
  auto width = [](const std::string& m) {
    World w = Empty(200, 60);
    Walls(w);
    Fill(w, 95, 20, 104, 50, m);
    w.Step(200);
    int lo = 200, hi = 0;
    for (int y = 0; y < 60; ++y)
      for (int x = 1; x < 199; ++x)
        if (w.At(x, y).material == Id(m) || w.At(x, y).material == Id("concrete"))
          lo = std::min(lo, x), hi = std::max(hi, x);
    return hi - lo;
  };
  EXPECT_LT(width("cement") * 2, width("water"));
}

}  // namespace sandfall::test
