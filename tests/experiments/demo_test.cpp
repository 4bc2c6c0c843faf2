// The demo scene (scenes/demo.png) left alone, as a player first opens it: its campfire, its
// tank of oil over water and its pours play out without wrecking one another.
#include <gtest/gtest.h>

#include <string>

#include "grid.h"
#include "sandfall/io.h"

namespace sandfall::test {
namespace {

// Two minutes of game time in the release suite. Under the sanitizers a step costs five to ten
// times as much, and what they look for is in the code a step runs: there the first 20 s, in
// which the campfire is at its height beside the tank.
#ifdef SANDFALL_SANITIZED
constexpr int kSeconds = 20;
#else
constexpr int kSeconds = 120;
#endif

/// The tank of the demo scene: the columns inside its walls, found from its water.
struct Tank {
  int x0 = 0, x1 = 0;
};

Tank FindTank(const World& w) {
  // The tank is the right of the two pools: the water of a row near the bottom, right half.
  Tank t{w.Width(), -1};
  const int y = w.Height() - 12;
  for (int x = w.Width() / 2; x < w.Width(); ++x)
    if (w.At(x, y).material == Id("water")) t.x0 = std::min(t.x0, x), t.x1 = std::max(t.x1, x);
  return t;
}

int64_t WaterIn(const World& w, const Tank& t) {
  int64_t n = 0;
  for (int y = 0; y < w.Height(); ++y)
    for (int x = t.x0; x <= t.x1; ++x) n += w.At(x, y).material == Id("water") ? 1 : 0;
  return n;
}

/// Cells in the tank that burn (flames, or burning particles) under the top of the water in
/// their column (the first of three cells of water one over another, so that a drop falling
/// into the tank is not its top): fire that sank under the water.
int64_t FireUnderWater(const World& w, const Tank& t) {
  const uint8_t water = Id("water");
  int64_t n = 0;
  for (int x = t.x0; x <= t.x1; ++x) {
    bool under = false;
    for (int y = 0; y + 2 < w.Height(); ++y) {
      const Cell& cell = w.At(x, y);
      under = under || (cell.material == water && w.At(x, y + 1).material == water &&
                        w.At(x, y + 2).material == water);
      if (under && (cell.Burning() || cell.material == Id("fire"))) ++n;
    }
  }
  return n;
}

World Demo() {
  WorldDef def = DefaultWorldDef();
  def.seed = 1, def.threads = 2;
  def.materials = Materials();
  return io::LoadScene(std::string(SANDFALL_SOURCE_DIR) + "/scenes/demo.png", def);
}

/// Steps `w` for kSeconds, checking every second that nothing burns under the tank's water;
/// returns the seconds at which something burnt.
int StepChecking(World& w, const Tank& tank) {
  int burning = 0;
  for (int s = 1; s <= kSeconds; ++s) {
    for (int i = 0; i < 60; ++i) w.Step();
    EXPECT_EQ(FireUnderWater(w, tank), 0) << "at " << s << " s";
    burning += Count(w, "fire") > 0 ? 1 : 0;
  }
  return burning;
}

TEST(DemoScene, LeftAloneItsTankKeepsItsWaterAndWhatBurnsBurnsOnTop) {
  World w = Demo();
  const Tank tank = FindTank(w);
  ASSERT_GT(tank.x1 - tank.x0, 100);
  const int64_t water = WaterIn(w, tank);
  EXPECT_GT(StepChecking(w, tank), 5) << "the campfire burns";
  EXPECT_GE(WaterIn(w, tank), water * 9 / 10) << "of " << water << " after " << kSeconds << " s";
}

TEST(DemoScene, ItsOilLitBurnsOnTopAndTheTankKeepsItsWater) {
  // A player drops a line of fire on the tank's oil.
  World w = Demo();
  const Tank tank = FindTank(w);
  ASSERT_GT(tank.x1 - tank.x0, 100);
  const int64_t water = WaterIn(w, tank), oil = Count(w, "oil");
  int top = 0;
  while (w.At((tank.x0 + tank.x1) / 2, top).material != Id("oil")) ++top;
  Brush brush;
  brush.radius = 1;
  w.PaintLine(tank.x0 + 2, top - 2, tank.x1 - 2, top - 2, Id("fire"), brush);
  EXPECT_GT(StepChecking(w, tank), 10) << "the oil burns";
  EXPECT_LT(Count(w, "oil"), oil) << "some of it burnt away";
  EXPECT_GE(WaterIn(w, tank), water * 9 / 10) << "of " << water << " after " << kSeconds << " s";
}

}  // namespace
}  // namespace sandfall::test
