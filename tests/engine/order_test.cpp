// The update order: blocks fall as blocks, nothing moves twice in a step, and there is no
// left/right bias.
#include <gtest/gtest.h>

#include <cmath>

#include "grid.h"

namespace sandfall::test {
namespace {

struct Position {
  int x = -1, y = -1;
};

Position Find(const World& w, const std::string& material) {
  const int id = w.Materials().Find(material);
  for (int y = 0; y < w.Height(); ++y)
    for (int x = 0; x < w.Width(); ++x)
      if (w.At(x, y).material == id) return {x, y};
  return {};
}

/// Whether cell `m` is of `material`, where "sand" counts wet sand too (sand soaks up water).
bool Is(const World& w, int m, const std::string& material) {
  if (material == "sand" && m == w.Materials().Find("wet_sand")) return true;
  return m == w.Materials().Find(material);
}

/// Mean x of the cells of `material`.
double CentreX(const World& w, const std::string& material) {
  double sum = 0;
  int64_t n = 0;
  for (int y = 0; y < w.Height(); ++y)
    for (int x = 0; x < w.Width(); ++x)
      if (Is(w, w.At(x, y).material, material)) sum += x, ++n;
  return sum / static_cast<double>(n);
}

/// An asymmetric scene and, if `mirror`, the same scene flipped left to right.
World Scene(bool mirror, uint64_t seed) {
  const int W = 200, H = 150;
  World w = Empty(W, H, seed);
  auto fill = [&](int x0, int y0, int x1, int y1, const char* m) {
    if (mirror) std::swap(x0, x1), x0 = W - 1 - x0, x1 = W - 1 - x1;
    Fill(w, x0, y0, x1, y1, m);
  };
  fill(0, H - 1, W - 1, H - 1, "wall");
  for (int i = 0; i < 50; ++i) fill(100 + i, 100 - i / 2, 100 + i, 100 - i / 2, "wall");
  fill(30, 10, 70, 50, "sand");
  fill(120, 20, 180, 40, "water");
  fill(10, 120, 60, 147, "water");
  return w;
}

}  // namespace

TEST(Order, FallingBlockStaysABlock) {
  World w = Empty(120, 300);
  Walls(w);
  const int x0 = 40, x1 = 79, y0 = 10, y1 = 39;  // 40 x 30 cells in mid-air
  Fill(w, x0, y0, x1, y1, "sand");
  const int sand = Id("sand");
  for (int step = 0; step < 200; ++step) {
    w.Step();
    int top = -1, bottom = -1;
    for (int y = 0; y < 300; ++y)
      for (int x = 0; x < 120; ++x)
        if (w.At(x, y).material == sand) {
          if (top < 0) top = y;
          bottom = y;
        }
    if (bottom >= 298) break;  // landed
    ASSERT_EQ(bottom - top, y1 - y0) << "the block stretched at step " << step;
    for (int y = top; y <= bottom; ++y)
      for (int x = x0; x <= x1; ++x)
        ASSERT_EQ(w.At(x, y).material, sand) << "a hole at " << x << "," << y << ", step " << step;
  }
  EXPECT_GT(Find(w, "sand").y, 200) << "it fell";
}

TEST(Order, FallingSandAcceleratesToItsTerminalSpeed) {
  World w = Empty(3, 400);
  Fill(w, 1, 0, 1, 0, "sand");
  int last = 0, fastest = 0;
  for (int step = 0; step < 80; ++step) {
    w.Step();
    const int y = Find(w, "sand").y;
    fastest = std::max(fastest, y - last);
    ASSERT_LE(y - last, 6) << "never faster than 6 cells per step";
    last = y;
  }
  EXPECT_EQ(fastest, 6);
  EXPECT_GT(last, 250);
}

TEST(Order, NoParticleMovesTwiceInOneStep) {
  // Single particles crossing chunk borders in both scan directions: each step moves each at
  // most its own reach.
  struct Case {
    const char* material;
    int x, y, max_dx, max_dy;
  };
  for (const Case& c : {Case{"water", 60, 1, 6, 6}, Case{"steam", 62, 70, 3, 1},
                        Case{"smoke", 126, 90, 2, 1}, Case{"sand", 63, 10, 0, 6}}) {
    World w = Empty(192, 100);
    Fill(w, 0, 99, 191, 99, "wall");
    Fill(w, c.x, c.y, c.x, c.y, c.material);
    Position last = Find(w, c.material);
    for (int step = 0; step < 120; ++step) {
      w.Step();
      const Position p = Find(w, c.material);
      if (p.x < 0) break;  // gone (condensed, faded)
      ASSERT_LE(std::abs(p.x - last.x), c.max_dx) << c.material << " step " << step;
      ASSERT_LE(std::abs(p.y - last.y), c.max_dy) << c.material << " step " << step;
      last = p;
    }
  }
}

TEST(Order, MirroredSceneGivesMirroredResult) {
  double sand_offset = 0, water_offset = 0;
  const int runs = 4;
  for (uint64_t seed = 1; seed <= runs; ++seed) {
    World a = Scene(false, seed), b = Scene(true, seed);
    a.Step(600);
    b.Step(600);
    // Mirrored centres of mass agree.
    sand_offset += CentreX(a, "sand") - (199 - CentreX(b, "sand"));
    water_offset += CentreX(a, "water") - (199 - CentreX(b, "water"));
    // So do the column profiles of sand, cell for cell within a small tolerance.
    double diff = 0;
    int64_t grains = 0;
    for (int x = 0; x < 200; ++x) {
      int ha = 0, hb = 0;
      for (int y = 0; y < 150; ++y) {
        ha += Is(a, a.At(x, y).material, "sand");
        hb += Is(b, b.At(199 - x, y).material, "sand");
      }
      diff += std::abs(ha - hb);
      grains += ha;
    }
    EXPECT_LT(diff / static_cast<double>(grains), 0.15) << "seed " << seed;
  }
  EXPECT_LT(std::abs(sand_offset / runs), 1.5);
  EXPECT_LT(std::abs(water_offset / runs), 3.0);
}

TEST(Order, SymmetricPourStaysCentred) {
  double offset = 0;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    World w = Empty(201, 120, seed);
    Walls(w);
    for (int s = 0; s < 1500; ++s) {
      if (s < 1000) w.Set(100, 3, Id("sand")), w.Set(100, 4, Id("water"));
      w.Step();
    }
    offset += CentreX(w, "sand") - 100 + CentreX(w, "water") - 100;
  }
  EXPECT_LT(std::abs(offset / 3), 1.5);
}

}  // namespace sandfall::test
