// Rigid bodies in the step: a piece whose support goes falls as one body and lands, its cells
// all kept, the same way run after run and at any thread count, and then sleeps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <utility>

#include "grid.h"

namespace sandfall::test {
namespace {

World WithBodies(int w, int h, int threads = 1) {
  WorldDef d = DefaultWorldDef();
  d.width = w, d.height = h, d.threads = threads, d.bodies = true;
  d.materials = Materials();
  World world(d);
  Walls(world);
  return world;
}

/// A 40x4 beam of wood on a wooden pillar standing on the floor, cut through under the beam.
World CutBeam(int threads = 1) {
  World w = WithBodies(120, 80, threads);
  Fill(w, 30, 30, 69, 33, "wood");   // the beam
  Fill(w, 48, 34, 51, 78, "wood");   // the pillar, on the floor (the wall at the bottom)
  Fill(w, 48, 40, 51, 43, "empty");  // cut: the beam and the pillar's top are loose
  return w;
}

/// The mean row of the cells of `material`.
double MeanRow(const World& w, const std::string& material) {
  const int id = Id(material);
  double sum = 0;
  int64_t n = 0;
  for (int y = 0; y < w.Height(); ++y)
    for (int x = 0; x < w.Width(); ++x)
      if (w.At(x, y).material == id) sum += y, ++n;
  return n ? sum / static_cast<double>(n) : 0.0;
}

TEST(BodiesStep, ABeamTooBigToMoveCutAtBothEndsHangsWhole) {
  // Wider than a body may be (kMaxBodySide): flooded from either cut, it is too big, and the
  // flood from the other cut, meeting what the first reached, must not take the rest as a body.
  for (const int wide : {kMaxBodySide + 20, kMaxBodySide + 200}) {
    World w = WithBodies(wide + 40, 80);
    Fill(w, 10, 30, wide + 29, 35, "wood");
    Fill(w, 10, 36, 19, 78, "wall"), Fill(w, wide + 20, 36, wide + 29, 78, "wall");
    const int64_t wood = Count(w, "wood");
    Fill(w, 20, 30, 20, 35, "empty"), Fill(w, wide + 19, 30, wide + 19, 35, "empty");
    w.Step(30);
    EXPECT_TRUE(w.Bodies().empty()) << wide << " cells wide";
    EXPECT_EQ(Count(w, "wood"), wood - 12) << wide;
    EXPECT_EQ(w.At(wide / 2, 30).material, Id("wood")) << wide << ": it hangs where it was";
  }
}

TEST(BodiesStep, ABeamCutAtBothEndsFallsAsOneBody) {
  for (const int wide : {200, 600}) {
    World w = WithBodies(wide + 80, 80);
    Fill(w, 10, 30, wide + 69, 35, "wood");
    Fill(w, 10, 36, 39, 78, "wall"), Fill(w, wide + 40, 36, wide + 69, 78, "wall");
    Fill(w, 39, 30, 39, 35, "empty"), Fill(w, wide + 40, 30, wide + 40, 35, "empty");
    w.Step(2);
    ASSERT_EQ(w.Bodies().size(), 1u) << wide << " cells wide";
    EXPECT_EQ(w.Bodies()[0].cells.size(), static_cast<size_t>(wide) * 6) << wide;
  }
}

TEST(BodiesStep, APillarCutThroughKeepsEveryCellAndItsLoosePartFallsIntoTheCut) {
  World w = CutBeam();
  const int64_t wood = Count(w, "wood");
  for (int i = 0; i < 400; ++i) {
    w.Step();
    ASSERT_EQ(Count(w, "wood"), wood) << "step " << i;
  }
  // The loose part (the beam and the pillar's top) came down the 4 rows of the cut onto the
  // stump, level, as it is balanced on it: the beam's arms now span rows 34 to 37.
  for (int x : {30, 40, 60, 69}) {
    EXPECT_EQ(w.At(x, 33).material, 0) << "column " << x;
    for (int y = 34; y <= 37; ++y) EXPECT_EQ(w.At(x, y).material, Id("wood")) << x << ", " << y;
  }
  for (int y = 40; y <= 43; ++y)
    EXPECT_EQ(w.At(49, y).material, Id("wood")) << "the cut, row " << y;
}

TEST(BodiesStep, ABodyAtRestSleepsAndChangesNothing) {
  World w = CutBeam();
  w.Step(600);
  const uint64_t rest = w.Hash();
  w.Step(100);
  EXPECT_EQ(w.Hash(), rest);
}

TEST(BodiesStep, TheSameRunGivesTheSameHashAtOneAndTwoThreads) {
  World a = CutBeam(1), b = CutBeam(1), c = CutBeam(2);
  for (int i = 0; i < 8; ++i) {
    a.Step(25), b.Step(25), c.Step(25);
    ASSERT_EQ(a.Hash(), b.Hash()) << "after " << (i + 1) * 25 << " steps";
    ASSERT_EQ(a.Hash(), c.Hash()) << "after " << (i + 1) * 25 << " steps";
  }
}

/// The rows of the world (top, bottom) that cells of `material` take, above row `below`.
std::pair<int, int> Rows(const World& w, const std::string& material, int below = 1 << 30) {
  const int id = Id(material);
  int top = w.Height(), bottom = -1;
  for (int y = 0; y < std::min(w.Height(), below); ++y)
    for (int x = 0; x < w.Width(); ++x)
      if (w.At(x, y).material == id) top = std::min(top, y), bottom = std::max(bottom, y);
  return {top, bottom};
}

/// A 12x8 block of `material` held at the bottom of a tank of water (rows 30..78) by a stalk of
/// the same material from the floor, then cut loose.
World BlockInTank(const std::string& material) {
  World w = WithBodies(80, 80);
  Fill(w, 1, 30, 78, 78, "water");
  Fill(w, 34, 66, 45, 73, material);
  Fill(w, 39, 74, 40, 78, material);  // the stalk, on the floor
  Fill(w, 39, 75, 40, 75, "water");   // cut: the block is loose
  return w;
}

TEST(BodiesStep, ABlockOfIceInWaterRisesToTheSurfaceAndFloatsThere) {
  World w = BlockInTank("ice");
  // Ice melts in warm water: at 0.5 C the block keeps its cells through the test.
  for (int y = 1; y < 79; ++y)
    for (int x = 1; x < 79; ++x) w.SetTemperature(x, y, 0.5f);
  for (int y = 66; y < 79; ++y)
    for (int x = 34; x <= 45; ++x) w.SetTemperature(x, y, 0.0f);
  w.Step(600);
  const auto [top, bottom] = Rows(w, "ice", 75);  // above the stalk's stump
  // Water's surface is at row 30 (less the stalk's cells): 917 kg/m^3 ice floats with about a
  // twelfth of its 8 rows above it.
  EXPECT_LE(top, 31) << "bottom " << bottom;
  EXPECT_GE(bottom, 31);
  EXPECT_LE(bottom, 40);
}

/// A 40x22 block of ice, wide enough to float flat, cut loose at the bottom of a wide, deep tank
/// of water, all at 0 C on a frosty day (the open air at -1 C): ice in water any warmer melts,
/// and in the time the tests watch it this one neither melts nor grows.
World WideIceTank() {
  static const std::shared_ptr<const MaterialTable> frosty = [] {
    const MaterialTable& table = *Materials();
    std::vector<MaterialDef> defs(table.Defs().begin(), table.Defs().end());
    defs[0].temperature = -1.0f;
    return std::make_shared<const MaterialTable>(
        defs, std::vector<ReactionDef>(table.Reactions().begin(), table.Reactions().end()));
  }();
  WorldDef d = DefaultWorldDef();
  d.width = 160, d.height = 100, d.bodies = true, d.materials = frosty;
  World w(d);
  Walls(w);
  Fill(w, 1, 40, 158, 98, "water");
  Fill(w, 60, 70, 99, 91, "ice");
  Fill(w, 79, 92, 80, 98, "ice");    // the stalk, on the floor
  Fill(w, 79, 93, 80, 93, "water");  // cut: the block is loose
  for (int y = 1; y < 99; ++y)
    for (int x = 1; x < 159; ++x) w.SetTemperature(x, y, 0.0f);
  return w;
}

TEST(BodiesStep, AFloatingBlockOfIceShowsAboutAnEleventhOfItsHeightAboveTheWater) {
  World w = WideIceTank();
  w.Step(900);
  const auto [top, bottom] = Rows(w, "ice", 92);
  // Water's surface away from the block: the mean of the top water cell's row over the columns
  // more than 5 cells from it. It is uneven by a row or two from one side of the tank to the
  // other (a column at the left edge had it a row higher than the mean).
  double surface = 0;
  int columns = 0;
  for (int x = 1; x < 159; ++x) {
    if (x >= 55 && x <= 104) continue;
    int y = 0;
    while (y < 99 && w.At(x, y).material != Id("water")) ++y;
    surface += y, ++columns;
  }
  surface /= columns;
  const double above = (surface - top) / (bottom - top + 1);
  // 917 kg/m^3 in 1000: 1/11 (9%) of it above, 2 of its 22 rows; a third row (13%) is too high.
  EXPECT_GE(above, 0.05) << "top " << top << " bottom " << bottom << " surface " << surface;
  EXPECT_LE(above, 0.11) << "top " << top << " bottom " << bottom << " surface " << surface;
}

TEST(BodiesStep, AFloatingBlockOfIceThatKeepsLosingCellsStaysAtTheSurface) {
  // The wide block, afloat; then a cell of it turns to water at every third step, as melting
  // does, and the body is rebuilt each time from the cells it kept.
  World w = WideIceTank();
  w.Step(400);
  int deepest = -100;  // how far its top came below the water's surface, rows
  for (int i = 1; i <= 500; ++i) {
    w.Step();
    ASSERT_EQ(w.Bodies().size(), 1u) << i;
    const BodyInfo b = w.Bodies()[0];
    if (i % 3 == 0) {
      const BodyCell& c = b.cells[(static_cast<size_t>(i) * 7919u) % b.cells.size()];
      w.Set(c.x, c.y, Id("water"));
    }
    int top = 100;
    for (const BodyCell& c : b.cells) top = std::min(top, c.y);
    int surface = 0;
    while (surface < 99 && w.At(5, surface).material != Id("water")) ++surface;
    deepest = std::max(deepest, top - surface);
  }
  // It floats with a row or two above the water to the end (167 cells of its 884 gone). A body
  // rebuilt with its centre of mass given its origin's speed gained the spin times their
  // distance at each rebuild, and dived 20 rows under.
  EXPECT_LE(deepest, 1);
}

TEST(BodiesStep, WoodFloatsHigherThanIceAndConcreteSinks) {
  World wood = BlockInTank("wood"), concrete = BlockInTank("concrete");
  wood.Step(600), concrete.Step(600);
  const auto [wood_top, wood_bottom] = Rows(wood, "wood", 75);
  EXPECT_LT(wood_top, 30);  // 700 kg/m^3: nearly a third of it above the water
  EXPECT_LE(wood_bottom, 38);
  const auto [top, bottom] = Rows(concrete, "concrete", 75);
  EXPECT_GE(top, 60) << "bottom " << bottom;  // 2400 kg/m^3: it stays on the bottom
}

TEST(BodiesStep, BlocksOfWoodCutLooseAnywhereInATankFloatLevelAndFallAsleep) {
  // Sixteen blocks, 12 cells wide and 5 to 8 high, cut loose at the tank's bottom at sixteen
  // places. With their lift counted in whole cells, one rocked for ever and others took a
  // thousand steps to be still; with it from their shapes under the surface, all sleep within
  // 330 to 660 steps, flat to 0.04 rad. (With the lift read at the end of the step
  // before, in whole cells, as it is read now, 14 of them rocked by up to 0.75 rad for ever.)
  for (int place = 0; place < 16; ++place) {
    World w = WithBodies(80, 80);
    Fill(w, 1, 30, 78, 78, "water");
    const int h = 5 + place % 4, x0 = 22 + place * 2;
    Fill(w, x0, 66, x0 + 11, 65 + h, "wood");
    Fill(w, x0 + 5, 66 + h, x0 + 6, 78, "wood");       // the stalk, on the floor
    Fill(w, x0 + 5, 67 + h, x0 + 6, 67 + h, "water");  // cut
    int slept = -1;
    for (int i = 1; i <= 800 && slept < 0; ++i) {
      w.Step();
      ASSERT_EQ(w.Bodies().size(), 1u) << "place " << place;
      if (!w.Bodies()[0].awake) slept = i;
    }
    EXPECT_GT(slept, 0) << "place " << place << ": still awake after 800 steps";
    const float tilt = std::remainder(w.Bodies()[0].angle, std::numbers::pi_v<float> / 2);
    EXPECT_LE(std::abs(tilt), 0.06f) << "place " << place;
    EXPECT_LT(w.Bodies()[0].y, 30) << "place " << place << ": it floats, its top above the water";
  }
}

TEST(BodiesStep, ABodyFloatingOnStillWaterFallsAsleepAndWakesWhenTheWaterGoes) {
  World w = BlockInTank("wood");
  w.Step(900);
  ASSERT_EQ(w.Bodies().size(), 1u);
  EXPECT_FALSE(w.Bodies()[0].awake) << "still bobbing after 900 steps";
  // The water it pushed aside as it last moved may still be finding its level.
  uint64_t rest = w.Hash();
  for (int i = 0; i < 200; ++i) {
    w.Step();
    const uint64_t now = w.Hash();
    if (now == rest) break;
    rest = now;
  }
  const BodyInfo asleep = w.Bodies()[0];
  w.Step(100);
  EXPECT_EQ(w.Hash(), rest) << "a floating body asleep changes nothing";
  EXPECT_EQ(w.Bodies()[0], asleep);
  const double afloat = MeanRow(w, "wood");
  for (int y = 1; y < 79; ++y)
    for (int x = 1; x < 79; ++x)
      if (w.At(x, y).material == Id("water")) w.Set(x, y, Id("empty"));
  w.Step(200);
  EXPECT_GT(MeanRow(w, "wood"), afloat + 20) << "the tank drained, it falls";
}

TEST(BodiesStep, ALoosePieceTooSmallForABodyCrumblesIntoItsPowder) {
  World w = WithBodies(60, 60);
  Fill(w, 20, 20, 22, 20, "glass");  // three cells of glass on a glass stalk from the ceiling
  Fill(w, 21, 1, 21, 19, "glass");
  const int64_t shards = Count(w, "broken_glass");
  Fill(w, 21, 19, 21, 19, "empty");  // cut
  w.Step(2);
  EXPECT_EQ(Count(w, "glass"), 18);  // the stalk, held by the ceiling
  EXPECT_EQ(Count(w, "broken_glass"), shards + 3);
  EXPECT_TRUE(w.Bodies().empty());
  w.Step(200);  // ... and the powder falls to the floor as powder does
  EXPECT_EQ(Rows(w, "broken_glass").second, 58);
}

TEST(BodiesStep, ABodyCutInTwoByAcidBecomesTwoBodies) {
  World w = WithBodies(100, 60);
  Fill(w, 20, 50, 79, 51, "wood");  // a plank on a stalk on the floor
  Fill(w, 49, 52, 50, 58, "wood");
  Fill(w, 49, 53, 50, 53, "empty");  // cut: it lands on the stalk's stump, in one piece
  w.Step(200);
  ASSERT_EQ(w.Bodies().size(), 1u);
  Fill(w, 34, 30, 34, 48, "acid");  // a thin stream of acid onto its left arm
  size_t most = 0;
  for (int i = 0; i < 600; ++i) {
    w.Step();
    most = std::max(most, w.Bodies().size());
  }
  EXPECT_GE(most, 2u);
  EXPECT_GE(w.Bodies().size(), 2u);
  // Every cell of every body is wood, and each is in one body only.
  std::set<std::pair<int, int>> cells;
  for (const BodyInfo& b : w.Bodies())
    for (const BodyCell& c : b.cells) {
      EXPECT_EQ(w.At(c.x, c.y).material, Id("wood"));
      EXPECT_TRUE(cells.insert({c.x, c.y}).second);
    }
}

TEST(BodiesStep, NoCellIsLostOrDoubledOverTenThousandStepsOfTumblingBodies) {
  World w = WithBodies(120, 90);
  Fill(w, 1, 70, 118, 88, "water");
  Fill(w, 60, 50, 62, 88, "wall");  // a wall in the tank to tumble over
  Brush brush;
  brush.body = true;
  brush.radius = 3;
  // (Not ice: it would melt in the warm water.)
  const std::string kinds[] = {"wood", "concrete", "glass", "metal"};
  std::vector<int64_t> want(4);
  const int64_t water = Count(w, "water");
  for (int i = 0; i < 10000; ++i) {
    // Every 500 steps a body dropped from the top, on alternate sides of the wall.
    if (i % 500 == 0 && i < 8000) {
      const int k = (i / 500) % 4;
      want[static_cast<size_t>(k)] += w.Paint(i % 1000 == 0 ? 40 : 80, 10, Id(kinds[k]), brush);
    }
    w.Step();
    if (i % 50 != 0) continue;
    // Glass that hits the bottom hard shatters, in part into broken glass, which counts with it.
    for (size_t k = 0; k < 4; ++k)
      ASSERT_EQ(Count(w, kinds[k]) + (k == 2 ? Count(w, "broken_glass") : 0), want[k])
          << kinds[k] << " at " << i;
    ASSERT_EQ(Count(w, "water"), water) << "at " << i;
    std::set<std::pair<int, int>> cells;
    for (const BodyInfo& b : w.Bodies())
      for (const BodyCell& c : b.cells) ASSERT_TRUE(cells.insert({c.x, c.y}).second) << "at " << i;
  }
  EXPECT_GT(w.Bodies().size(), 10u);
}

TEST(BodiesStep, WhatTheBodyBrushPaintsFallsAsOneBody) {
  World w = WithBodies(80, 80);
  Fill(w, 1, 1, 78, 1, "wood");  // wood along the ceiling: a body painted against it is its own
  Brush brush;
  brush.body = true;
  brush.radius = 4;
  const int64_t painted = w.Paint(40, 6, Id("wood"), brush);
  w.Step();
  ASSERT_EQ(w.Bodies().size(), 1u);
  EXPECT_EQ(static_cast<int64_t>(w.Bodies()[0].cells.size()), painted);
  w.Step(300);
  EXPECT_EQ(Rows(w, "wood").second, 78);  // on the floor
  EXPECT_EQ(Count(w, "wood"), painted + 78);
}

TEST(BodiesStep, ABodyBrushStrokeAtLowDensityIsLaidDownWholeAsOneBody) {
  // Sprinkled, a stroke would be as many bodies as specks (a 300-radius dab: 23,970).
  World w = WithBodies(80, 80);
  Brush brush;
  brush.body = true, brush.radius = 6, brush.density = 0.3f;
  const int64_t painted = w.Paint(40, 20, Id("wood"), brush);
  Brush whole = brush;
  whole.body = false, whole.density = 1.0f;
  World solid = WithBodies(80, 80);
  EXPECT_EQ(painted, solid.Paint(40, 20, Id("wood"), whole));
  w.Step();
  ASSERT_EQ(w.Bodies().size(), 1u);
  EXPECT_EQ(static_cast<int64_t>(w.Bodies()[0].cells.size()), painted);
  EXPECT_EQ(w.LastStepStats().bodies_refused, 0);
}

TEST(BodiesStep, AStrokeTooBigForABodyStaysWhereItWasPainted) {
  // 40,401 cells (a body is at most 8192).
  World w = WithBodies(300, 300);
  Brush brush;
  brush.body = true, brush.square = true, brush.radius = 100;
  const int64_t painted = w.Paint(150, 120, Id("wood"), brush);
  w.Step();
  EXPECT_TRUE(w.Bodies().empty());
  EXPECT_EQ(w.LastStepStats().bodies_refused, 1);
  const auto rows = Rows(w, "wood");
  w.Step(30);
  EXPECT_EQ(Rows(w, "wood"), rows) << "it stays put, static";
  EXPECT_EQ(Count(w, "wood"), painted);
  EXPECT_EQ(w.LastStepStats().bodies_refused, 0) << "said once, at the step after the stroke";
}

TEST(BodiesStep, AStrokeOverTheWholeWorldListsNoCellsAndStaysStatic) {
  // 600x600 cells painted with the body brush in one step, more than 64 bodies of 4096 cells
  // hold: no body is made of it, and the stroke keeps no list of its cells.
  World w = WithBodies(600, 600);
  Brush brush;
  brush.body = true, brush.square = true, brush.radius = 300, brush.density = 0.5f;
  const int64_t painted = w.Paint(300, 300, Id("wood"), brush);
  EXPECT_EQ(painted, 600 * 600) << "every cell, laid down whole";
  w.Step(3);
  EXPECT_TRUE(w.Bodies().empty());
  EXPECT_EQ(Count(w, "wood"), painted);
}

TEST(BodiesStep, AWorldHoldsAtMostSixtyFourBodiesAndTheRestOfAStrokeStaysStatic) {
  World w = WithBodies(400, 200);
  Brush brush;
  brush.body = true, brush.square = true, brush.radius = 1;
  int64_t painted = 0;
  for (int i = 0; i < 100; ++i)  // 100 separate 3x3 dabs in one stroke: 100 parts
    painted += w.Paint(10 + (i % 50) * 7, 20 + (i / 50) * 10, Id("wood"), brush);
  w.Step();
  EXPECT_EQ(w.Bodies().size(), size_t{kMaxBodies});
  EXPECT_EQ(w.LastStepStats().bodies_refused, 100 - kMaxBodies);
  w.Step(200);
  EXPECT_EQ(Count(w, "wood"), painted);
  // A later stroke finds no room either.
  w.Paint(200, 100, Id("wood"), brush);
  w.Step();
  EXPECT_EQ(w.Bodies().size(), size_t{kMaxBodies});
  EXPECT_EQ(w.LastStepStats().bodies_refused, 1);
}

TEST(BodiesStep, AMetalBarSparkedAsItFallsCarriesItsPulseAlongIt) {
  // The step looks for charge only while some cell holds it: a body that moves charged cells
  // keeps it looking, and the pulse runs along the falling bar, a cell a step, as along a wire.
  World w = WithBodies(80, 80);
  Brush brush;
  brush.body = true;
  brush.radius = 0;
  for (int x = 20; x < 60; ++x) w.Paint(x, 10, Id("metal"), brush);
  w.Step(5);
  ASSERT_EQ(w.Bodies().size(), 1u);
  const std::vector<BodyCell> before = w.Bodies()[0].cells;
  auto left = std::min_element(before.begin(), before.end(),
                               [](const BodyCell& a, const BodyCell& b) { return a.x < b.x; });
  ASSERT_TRUE(w.Bodies()[0].awake) << "falling";
  Brush dot;
  dot.radius = 0;
  ASSERT_EQ(w.Spark(left->x, left->y, dot), 1);
  w.Step(20);
  const BodyInfo bar = w.Bodies()[0];
  int front = -1, lowest = 0;
  for (const BodyCell& c : bar.cells) {
    lowest = std::max(lowest, c.y);
    if (w.ChargeAt(c.x, c.y) == Charge::kPulse) front = std::max(front, c.x);
  }
  EXPECT_GT(lowest, left->y + 5) << "it fell on";
  EXPECT_NEAR(front - left->x, 20, 2) << "the pulse ran 20 cells along it in 20 steps";
}

TEST(BodiesStep, RestoredBodiesGoOnAsTheSameRunFromThere) {
  World a = CutBeam();
  a.Step(30);  // the beam is falling
  const std::vector<BodyInfo> bodies = a.Bodies();
  ASSERT_FALSE(bodies.empty());
  ASSERT_TRUE(bodies[0].awake);
  World b = CutBeam(), c = CutBeam();
  std::vector<Cell> cells;
  for (int y = 0; y < a.Height(); ++y)
    for (int x = 0; x < a.Width(); ++x) cells.push_back(a.At(x, y));
  for (World* w : {&b, &c}) {
    w->Restore(cells, a.StepCount(), a.Edits());
    w->RestoreBodies(bodies);
    EXPECT_EQ(w->Bodies(), bodies);
  }
  b.Step(300), c.Step(300);
  EXPECT_EQ(b.Hash(), c.Hash());
  EXPECT_EQ(b.Bodies(), c.Bodies());
  EXPECT_EQ(Count(b, "wood"), Count(a, "wood"));
}

TEST(BodiesStep, BadBodiesAreRefusedByName) {
  World w = CutBeam();
  w.Step(30);
  std::vector<BodyInfo> bodies = w.Bodies();
  ASSERT_FALSE(bodies.empty());
  std::vector<BodyInfo> twice = bodies;
  twice.push_back(bodies[0]);
  EXPECT_THROW(w.RestoreBodies(twice), std::invalid_argument);
  std::vector<BodyInfo> outside = bodies;
  outside[0].cells[0].x = -1;
  EXPECT_THROW(w.RestoreBodies(outside), std::invalid_argument);
  std::vector<BodyInfo> air = bodies;
  air[0].cells[0].x = 5, air[0].cells[0].y = 5;  // an empty cell
  EXPECT_THROW(w.RestoreBodies(air), std::invalid_argument);
}

TEST(BodiesStep, ABodyPositionedFarOutsideTheWorldIsRefused) {
  // At x = 2^31 its placement overflowed (-2147483648 - 6).
  World w = CutBeam();
  w.Step(30);
  const std::vector<BodyInfo> bodies = w.Bodies();
  ASSERT_FALSE(bodies.empty());
  for (const float far : {2147483648.0f, -2147483648.0f, 3.0f * kMaxWorldSide}) {
    for (const bool along_x : {true, false}) {
      std::vector<BodyInfo> moved = bodies;
      (along_x ? moved[0].x : moved[0].y) = far;
      try {
        w.RestoreBodies(moved);
        ADD_FAILURE() << "a body at " << far << " was restored";
      } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("body 0's position"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("is too far outside the world"), std::string::npos);
      }
    }
  }
  w.RestoreBodies(bodies);  // where it was, it goes on
  w.Step(5);
  EXPECT_EQ(w.Bodies().size(), bodies.size());
}

TEST(BodiesStep, WithoutBodiesACutPieceStaysWhereItIs) {
  WorldDef d = DefaultWorldDef();
  d.width = 120, d.height = 80, d.bodies = false;
  d.materials = Materials();
  World w(d);
  Walls(w);
  Fill(w, 30, 30, 69, 33, "wood");
  Fill(w, 48, 34, 51, 78, "wood");
  Fill(w, 48, 40, 51, 43, "empty");
  w.Step(100);
  EXPECT_EQ(Rows(w, "wood").first, 30);
  EXPECT_TRUE(w.Bodies().empty());
}

/// A tall world with a square body of wood asleep on a shelf of wall near the top (rows 0 to
/// 127), the rest of it seven chunks of 64 rows below, far from any body until the shelf goes;
/// with a floor of wall across row `floor` if it is not 0.
World BodyOnAShelf(int floor = 0) {
  World w = WithBodies(128, 448);
  Fill(w, 1, 60, 126, 60, "wall");
  if (floor != 0) Fill(w, 1, floor, 126, floor, "wall");
  Brush brush;
  brush.body = true, brush.square = true, brush.radius = 4;
  w.Paint(64, 40, Id("wood"), brush);
  w.Step(300);
  return w;
}

TEST(BodiesStep, ABodyFallsThroughWhereASupportWentWhileNoBodyWasNearAndLandsOnOneMadeThen) {
  World w = BodyOnAShelf(200);
  ASSERT_EQ(w.Bodies().size(), 1u);
  ASSERT_EQ(Rows(w, "wood").second, 59);
  // Far below the body the floor at row 200 goes, one at row 260 comes and goes, and one at row
  // 320 comes.
  Fill(w, 1, 200, 126, 200, "empty");
  Fill(w, 1, 260, 126, 260, "wall");
  w.Step(20);
  Fill(w, 1, 260, 126, 260, "empty");
  Fill(w, 1, 320, 126, 320, "wall");
  w.Step(20);
  Fill(w, 1, 60, 126, 60, "empty");  // the shelf goes: the body falls
  w.Step(300);
  EXPECT_EQ(Rows(w, "wood").second, 319);
}

TEST(BodiesStep, ABodyLandsOnAPileOfSandThatSettledWhileNoBodyWasNear) {
  World w = BodyOnAShelf();
  ASSERT_EQ(Rows(w, "wood").second, 59);
  for (int y = 446; y >= 360; y -= 20) {  // poured in layers, each settling before the next
    Fill(w, 1, std::max(y - 19, 360), 126, y, "sand");
    w.Step(30);
  }
  const int sand_top = Rows(w, "sand").first;
  Fill(w, 1, 60, 126, 60, "empty");
  w.Step(300);
  // On the sand, at most a row pressed into it, and not down through it to the floor.
  const int bottom = Rows(w, "wood").second;
  EXPECT_GE(bottom, sand_top - 1) << "sand from row " << sand_top;
  EXPECT_LE(bottom, sand_top + 1) << "sand from row " << sand_top;
  EXPECT_LE(Rows(w, "sand").first, sand_top + 2);
}

TEST(BodiesStep, AFallingBodyPushesWaterAsideAndLosesNone) {
  World w = WithBodies(100, 80);
  Fill(w, 1, 60, 98, 78, "water");
  Fill(w, 40, 20, 55, 27, "wood");
  Fill(w, 47, 1, 48, 19, "wood");  // a rope from the ceiling holds it up...
  const int64_t water = Count(w, "water"), wood = Count(w, "wood");
  Fill(w, 47, 10, 48, 11, "empty");  // ... until it is cut
  for (int i = 0; i < 300; ++i) {
    w.Step();
    ASSERT_EQ(Count(w, "water"), water) << "step " << i;
    ASSERT_EQ(Count(w, "wood"), wood - 4) << "step " << i;
  }
  // It falls in, then floats up: wood is lighter than water.
  EXPECT_LT(MeanRow(w, "wood"), 62.0);
}

}  // namespace
}  // namespace sandfall::test
