// World: sizes, edges, painting, counts.
#include <gtest/gtest.h>

#include <climits>

#include <random>

#include "grid.h"

namespace sandfall::test {

TEST(World, DefaultsAreASixHundredSquareWorld) {
  WorldDef def = DefaultWorldDef();
  EXPECT_EQ(def.width, 600);
  EXPECT_EQ(def.height, 600);
  def.materials = Materials();
  World w(def);
  EXPECT_EQ(w.Width(), 600);
  EXPECT_EQ(w.Particles(), 0);
}

TEST(World, RejectsBadSizesAndMissingMaterials) {
  for (auto [w, h] : {std::pair{0, 10}, {10, 0}, {-1, 5}, {8193, 1}, {1, 8193}}) {
    WorldDef def = DefaultWorldDef();
    def.width = w, def.height = h, def.materials = Materials();
    EXPECT_THROW(World{def}, std::invalid_argument) << w << "x" << h;
  }
  WorldDef def = DefaultWorldDef();
  EXPECT_THROW(World{def}, std::invalid_argument);
}

TEST(World, TinyWorldsStepSafely) {
  for (auto [w, h] : {std::pair{1, 1}, {1, 50}, {50, 1}, {2, 2}, {65, 1}, {1, 65}}) {
    World world = Empty(w, h);
    std::mt19937 rng(static_cast<unsigned>(w * 100 + h));
    const char* names[] = {"sand", "water", "oil", "fire", "steam", "smoke", "cement", "wood"};
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (rng() % 2) world.Set(x, y, Id(names[rng() % 8]));
    for (int i = 0; i < 500; ++i) world.Step();
    int64_t total = 0;
    for (int64_t n : world.Counts()) total += n;
    EXPECT_EQ(total, int64_t{w} * h);
  }
}

TEST(World, EdgesHoldLikeWalls) {
  World w = Empty(30, 30);
  Fill(w, 0, 0, 29, 9, "stone");
  Fill(w, 0, 10, 29, 19, "water");
  w.Step(1000);
  EXPECT_EQ(Count(w, "stone"), 300);
  EXPECT_EQ(Count(w, "water"), 300);
  for (int x = 0; x < 30; ++x) EXPECT_EQ(w.At(x, 29).material, Id("stone"));
}

TEST(World, CountsAreConservedWhereNoReactionRuns) {
  World w = Empty(160, 120, 9);
  std::mt19937 rng(4);
  // (Sand soaks up water: wet sand stands in for it.)
  const char* names[] = {"wet_sand", "water", "oil", "stone"};
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 160; ++x)
      if (rng() % 10 < 6) w.Set(x, y, Id(names[rng() % 4]));
  const std::vector<int64_t> before = w.Counts();
  for (int i = 0; i < 20; ++i) {
    w.Step(100);
    EXPECT_EQ(w.Counts(), before);
  }
}

Brush Of(int radius, float density = 1.0f, int only_over = -1, bool square = false) {
  Brush b;
  b.radius = radius, b.density = density, b.only_over = only_over, b.square = square;
  return b;
}

TEST(World, PaintFillsADiscAtTheGivenDensity) {
  World w = Empty(100, 100);
  const int64_t all = w.Paint(50, 50, Id("wall"), Of(10));
  EXPECT_NEAR(static_cast<double>(all), 3.14159 * 10 * 10, 40);
  EXPECT_EQ(w.At(50, 50).material, Id("wall"));
  EXPECT_EQ(w.At(50, 39).material, 0);
  World v = Empty(100, 100);
  const int64_t sprinkled = v.Paint(50, 50, Id("sand"), Of(20, 0.25f));
  EXPECT_NEAR(static_cast<double>(sprinkled), 0.25 * 3.14159 * 400, 80);
}

TEST(World, SquareBrushPaintsASquare) {
  World w = Empty(40, 40);
  EXPECT_EQ(w.Paint(20, 20, Id("wall"), Of(3, 1.0f, -1, true)), 49);
  EXPECT_EQ(w.At(23, 23).material, Id("wall"));
  EXPECT_EQ(w.At(24, 23).material, 0);
}

TEST(World, PaintCanReplaceOnlyOneMaterial) {
  World w = FromGrid({"wwww", "....", "ssss"});
  w.Paint(1, 1, Id("oil"), Of(5, 1.0f, Id("water")));
  EXPECT_EQ(Show(ToGrid(w)), Show({"oooo", "....", "ssss"}));
  w.Paint(1, 1, Id("sand"), Of(5, 1.0f, 0));  // only over empty
  EXPECT_EQ(Show(ToGrid(w)), Show({"oooo", "ssss", "ssss"}));
  w.Paint(1, 1, 0, Of(5));  // erase everything
  EXPECT_EQ(w.Particles(), 0);
}

TEST(World, AFastStrokeIsAContinuousLine) {
  World w = Empty(200, 50);
  w.PaintLine(10, 10, 190, 40, Id("wall"), Of(1));
  for (int x = 10; x <= 190; ++x) {
    bool any = false;
    for (int y = 0; y < 50; ++y) any = any || w.At(x, y).material == Id("wall");
    ASSERT_TRUE(any) << "gap at x=" << x;
  }
}

TEST(World, LinesMayEndFarOutsideTheWorld) {
  // Ends further out than any world (replays allow 100,000; the API any int), with both
  // brushes: the part inside is painted, and nothing overflows.
  World w = Empty(40, 30);
  EXPECT_EQ(w.PaintLine(-100000, 5, 100000, 5, Id("wall"), Of(1, 1.0f, -1, true)), 40 * 3);
  EXPECT_EQ(w.PaintLine(20, INT_MIN, 20, INT_MAX, Id("sand"), Of(0, 1.0f, -1, true)), 30);
  // A round brush along the diagonal from one corner of the ints to the other erases what
  // the same diagonal with near ends does.
  World near = Empty(40, 30);
  near.PaintLine(-100000, 5, 100000, 5, Id("wall"), Of(1, 1.0f, -1, true));
  near.PaintLine(20, -50, 20, 50, Id("sand"), Of(0, 1.0f, -1, true));
  const int64_t erased = w.PaintLine(INT_MAX, INT_MAX, INT_MIN, INT_MIN, 0, Of(2));
  EXPECT_GT(erased, 0);
  EXPECT_EQ(near.PaintLine(1000, 1000, -1000, -1000, 0, Of(2)), erased);
  EXPECT_EQ(Show(ToGrid(w)), Show(ToGrid(near)));
}

TEST(World, RectangleAndFloodFill) {
  World w = Empty(30, 30);
  EXPECT_EQ(w.PaintRect(25, 25, 5, 5, Id("wall"), Of(0)), 21 * 21);
  EXPECT_EQ(w.PaintRect(6, 6, 24, 24, 0, Of(0)), 19 * 19);  // hollow it out
  EXPECT_EQ(w.Fill(15, 15, Id("water")), 19 * 19);          // fills the inside only
  EXPECT_EQ(w.At(2, 2).material, 0);
  EXPECT_EQ(w.Fill(2, 2, Id("sand")), 30 * 30 - 21 * 21);
}

TEST(World, PaintedSandStartsFalling) {
  World w = Empty(10, 10);
  w.Step(50);  // everything asleep
  w.Paint(5, 2, Id("sand"), Of(0));
  w.Step();
  EXPECT_EQ(w.At(5, 3).material, Id("sand"));
}

}  // namespace sandfall::test
