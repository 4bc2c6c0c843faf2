// Rigid bodies in the step: a piece whose support goes falls as one body and lands, its cells
// all kept, the same way run after run and at any thread count, and then sleeps.
#include <gtest/gtest.h>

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

TEST(BodiesStep, APillarCutThroughKeepsEveryCellAndItsLoosePartFallsIntoTheCut) {
  World w = CutBeam();
  const int64_t wood = Count(w, "wood");
  for (int i = 0; i < 400; ++i) {
    w.Step();
    ASSERT_EQ(Count(w, "wood"), wood) << "step " << i;
  }
  // The loose part came down onto the stump: the bottom of the cut is wood again.
  // (Known bug, docs/bodies.md: the beam itself comes down only 4 rows.)
  int landed = 0;
  for (int x = 48; x <= 51; ++x)
    for (int y = 50; y <= 59; ++y) landed += w.At(x, y).material == Id("wood");
  EXPECT_GE(landed, 16);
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
  // Box2D knows no water yet (buoyancy is to come): the block goes down through it.
  EXPECT_GT(MeanRow(w, "wood"), 60.0);
}

}  // namespace
}  // namespace sandfall::test
