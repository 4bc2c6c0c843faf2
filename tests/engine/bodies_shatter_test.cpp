// Brittle bodies break on a hard impact: glass dropped from high shatters into shards and powder,
// a short drop leaves it whole, ice takes a higher drop, wood, concrete and metal never break;
// no cell is lost and the cracks are the same at any thread count.
#include <gtest/gtest.h>

#include <set>

#include "bodies/shatter.h"
#include "grid.h"

namespace sandfall::test {
namespace {

/// A world where a `width` x `thick` slab of `material` falls `drop` rows onto the floor (the
/// world's wall): it hangs by a one-cell nub that is taken away, which lets it loose.
World Drop(const std::string& material, int drop, int threads = 1, int width = 30, int thick = 4) {
  WorldDef d = DefaultWorldDef();
  d.width = width + 40, d.height = drop + thick + 8, d.threads = threads, d.bodies = true;
  d.materials = Materials();
  World w(d);
  Walls(w);
  const int bottom = d.height - 2 - drop;  // the slab's bottom row: `drop` empty rows below it
  Fill(w, 20, bottom - thick + 1, 20 + width - 1, bottom, material);
  Fill(w, 20 + width / 2, bottom + 1, 20 + width / 2, bottom + 1, material);
  Fill(w, 20 + width / 2, bottom + 1, 20 + width / 2, bottom + 1, "empty");
  return w;
}

struct Outcome {
  size_t bodies = 0;
  int64_t solid = 0, powder = 0;  // cells of the material and of its crumbles_into
};

/// Drops the slab and lets it come to rest.
Outcome DropAndSee(const std::string& material, const std::string& powder, int drop) {
  World w = Drop(material, drop);
  w.Step(drop + 200);
  return {w.Bodies().size(), Count(w, material), Count(w, powder)};
}

TEST(BodiesShatter, AGlassSlabDroppedSixtyRowsShattersIntoShardsAndPowder) {
  World w = Drop("glass", 60);
  const int64_t glass = Count(w, "glass"), shards = Count(w, "broken_glass");
  w.Step(260);
  EXPECT_GE(w.Bodies().size(), 4u);
  EXPECT_GT(Count(w, "broken_glass"), shards + 4);
  EXPECT_EQ(Count(w, "glass") + Count(w, "broken_glass"), glass + shards);
  // The powder is near where the slab landed, on the floor under it.
  const int floor = w.Height() - 2;
  int near = 0;
  for (int x = 0; x < w.Width(); ++x)
    for (int y = floor - 6; y <= floor; ++y) near += w.At(x, y).material == Id("broken_glass");
  EXPECT_EQ(near, Count(w, "broken_glass") - shards);
}

/// A pane of glass `thick` rows deep held between two wall pillars, in the static world, with a
/// 10x10 block of `block` hanging `drop` rows above its middle by a nub that is taken away.
World PaneUnder(const std::string& block, int drop, int thick = 3) {
  WorldDef d = DefaultWorldDef();
  d.width = 80, d.height = drop + 60, d.bodies = true;
  d.materials = Materials();
  World w(d);
  Walls(w);
  const int pane = drop + 22;  // the pane's top row
  Fill(w, 10, pane, 14, d.height - 1, "wall"), Fill(w, 65, pane, 69, d.height - 1, "wall");
  Fill(w, 15, pane, 64, pane + thick - 1, "glass");
  Fill(w, 35, pane - drop - 10, 44, pane - drop - 1, block);
  Fill(w, 40, pane - drop - 11, 40, pane - drop - 11, block);  // the nub, to a wall above
  Fill(w, 40, 1, 40, pane - drop - 12, "wall");
  Fill(w, 40, pane - drop - 11, 40, pane - drop - 11, "empty");
  return w;
}

/// The lowest row the block's cells reach, and the cells of it.
int LowestRow(const World& w, const std::string& material) {
  int lowest = -1;
  for (int y = 0; y < w.Height(); ++y)
    for (int x = 0; x < w.Width(); ++x)
      if (w.At(x, y).material == Id(material)) lowest = y;
  return lowest;
}

TEST(BodiesShatter, AMetalBlockDroppedFromHighBreaksThroughAGlassPaneInTheStaticWorld) {
  World w = PaneUnder("metal", 60);
  const int64_t glass = Count(w, "glass");
  const int pane = 60 + 22;
  w.Step(400);
  EXPECT_GT(Count(w, "broken_glass"), 10);
  EXPECT_EQ(Count(w, "glass") + Count(w, "broken_glass"), glass);  // nothing lost
  EXPECT_GT(LowestRow(w, "metal") - 9, pane + 2) << "the block went through the pane";
  EXPECT_EQ(LowestRow(w, "metal"), w.Height() - 2) << "and lies on the floor";
  EXPECT_EQ(Count(w, "metal"), 100);
}

TEST(BodiesShatter, AGlassPaneTakesALowDropAndAWoodenBlockFromHigh) {
  for (const auto& [block, drop] : {std::pair<std::string, int>{"metal", 2}, {"wood", 8}}) {
    World w = PaneUnder(block, drop);
    const int64_t glass = Count(w, "glass");
    w.Step(300);
    EXPECT_EQ(Count(w, "glass"), glass) << block << " from " << drop << " rows";
    EXPECT_EQ(Count(w, "broken_glass"), 0) << block << " from " << drop << " rows";
    EXPECT_LT(LowestRow(w, block), drop + 22) << block << " rests on the pane";
  }
}

TEST(BodiesShatter, AGlassSlabDroppedOneOrTwoRowsStaysWhole) {
  for (int drop : {1, 2}) {
    const Outcome o = DropAndSee("glass", "broken_glass", drop);
    EXPECT_EQ(o.bodies, 1u) << drop << " rows";
    EXPECT_EQ(o.solid, 30 * 4) << drop << " rows";
  }
}

TEST(BodiesShatter, IceSurvivesTheDropThatBreaksGlassButBreaksFromMuchHigher) {
  const Outcome glass = DropAndSee("glass", "broken_glass", 30);
  EXPECT_GE(glass.bodies, 2u);
  const Outcome ice30 = DropAndSee("ice", "snow", 30);
  EXPECT_EQ(ice30.bodies, 1u);
  EXPECT_EQ(ice30.solid, 30 * 4);
  const Outcome ice120 = DropAndSee("ice", "snow", 120);
  EXPECT_GE(ice120.bodies, 2u);
  EXPECT_GT(ice120.powder, 0);
  // Ice breaks into a few chunks where glass from as high shatters into more pieces.
  const Outcome glass120 = DropAndSee("glass", "broken_glass", 120);
  EXPECT_GT(glass120.bodies + 0u, ice120.bodies);
}

TEST(BodiesShatter, WoodConcreteAndMetalNeverShatter) {
  for (const char* m : {"wood", "concrete", "metal"}) {
    World w = Drop(m, 120);
    const int64_t n = Count(w, m);
    w.Step(320);
    EXPECT_EQ(w.Bodies().size(), 1u) << m;
    EXPECT_EQ(Count(w, m), n) << m;
  }
}

/// A 30x6 slab of glass let loose two rows above the floor (a body lying on it a few steps later:
/// glass on the floor is part of the static world, and only bodies break), and a 10x10 block of
/// `hitter` let loose at the same time `drop` rows above it.
World HitFromAbove(const std::string& hitter, int drop) {
  WorldDef d = DefaultWorldDef();
  d.width = 80, d.height = drop + 30, d.bodies = true;
  d.materials = Materials();
  World w(d);
  Walls(w);
  const int floor = d.height - 2;
  Fill(w, 20, floor - 7, 49, floor - 2, "glass");
  Fill(w, 35, floor - 1, 35, floor - 1, "glass");
  Fill(w, 35, floor - 1, 35, floor - 1, "empty");
  const int top = floor - 8 - drop - 9;
  Fill(w, 30, top, 39, top + 9, hitter);
  Fill(w, 35, top + 10, 35, top + 10, hitter);
  Fill(w, 35, top + 10, 35, top + 10, "empty");
  return w;
}

TEST(BodiesShatter, APaneOnTheFloorBreaksUnderAHeavyBlockDroppedOnItButNotUnderALightOne) {
  World metal = HitFromAbove("metal", 40), wood = HitFromAbove("wood", 40);
  const int64_t glass = Count(metal, "glass");
  metal.Step(200), wood.Step(200);
  EXPECT_LT(Count(metal, "glass"), glass);  // steel, 3 times as dense as glass: it breaks
  EXPECT_GE(metal.Bodies().size(), 4u);
  EXPECT_EQ(Count(wood, "glass"), glass);  // wood, a third as dense: it holds
}

TEST(BodiesShatter, NoCellIsLostWhenGlassShatters) {
  World w = Drop("glass", 90);
  const int64_t all = Count(w, "glass") + Count(w, "broken_glass");
  for (int i = 0; i < 400; ++i) {
    w.Step();
    ASSERT_EQ(Count(w, "glass") + Count(w, "broken_glass"), all) << "step " << i;
  }
  EXPECT_GE(w.Bodies().size(), 4u);
}

TEST(BodiesShatter, ShatteringGivesTheSameHashRunAfterRunAndAtOneAndTwoThreads) {
  World a = Drop("glass", 60, 1), b = Drop("glass", 60, 1), c = Drop("glass", 60, 2);
  for (int i = 0; i < 12; ++i) {
    a.Step(25), b.Step(25), c.Step(25);
    ASSERT_EQ(a.Hash(), b.Hash()) << "after " << (i + 1) * 25 << " steps";
    ASSERT_EQ(a.Hash(), c.Hash()) << "after " << (i + 1) * 25 << " steps";
  }
  EXPECT_GE(a.Bodies().size(), 4u);
}

TEST(BodiesShatter, AFlatLandingIsAnImpactOnTheMiddleOfTheBottomAtTheSpeedOfTheFall) {
  std::vector<bodies::Point> cells;
  for (int y = 10; y < 14; ++y)
    for (int x = 0; x < 20; ++x) cells.push_back({x, y});
  bodies::BodyState before, after;
  before.vy = 5.0f;
  after.vy = 0.0f;
  const bodies::Impact i = bodies::FindImpact(cells, before, after, 0.25f);
  EXPECT_NEAR(i.speed, 5.25f, 1e-4);  // the fall's speed and the gravity of the step it stopped
  EXPECT_NEAR(i.x, 10.0f, 1e-3);
  EXPECT_GT(i.y, 12.5f);  // in the bottom rows
}

TEST(BodiesShatter, AHarderImpactCracksIntoMoreShardsAndMorePowder) {
  std::vector<bodies::Point> cells;
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 40; ++x) cells.push_back({x, y});
  const std::vector<uint8_t> flags(cells.size(), bodies::kBreaks | bodies::kPowders);
  const bodies::Impact at{6.0f, 20.0f, 6.0f};
  auto count = [&](float severity, size_t& shards, size_t& powder) {
    const std::vector<int32_t> l = bodies::Crack(cells, flags, at, severity, 7);
    std::set<int32_t> s;
    powder = 0;
    for (const int32_t v : l) {
      if (v == bodies::kPowder)
        ++powder;
      else
        s.insert(v);
    }
    shards = s.size();
  };
  size_t soft_shards, soft_powder, hard_shards, hard_powder;
  count(1.0f, soft_shards, soft_powder);
  count(2.0f, hard_shards, hard_powder);
  EXPECT_GE(soft_shards, 2u);
  EXPECT_GT(hard_shards, soft_shards);
  EXPECT_GT(hard_powder, soft_powder);
  // Cells that do not break stay in no shard.
  std::vector<uint8_t> tough(cells.size(), 0);
  for (const int32_t v : bodies::Crack(cells, tough, at, 2.0f, 7)) EXPECT_EQ(v, 0);
}

}  // namespace
}  // namespace sandfall::test
