// Physics: bodies fall with the engine's gravity, land on the static world, tumble down slopes,
// sleep at rest, notice when the ground under them is rebuilt, and do it all the same way twice.
#include "bodies/physics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <functional>
#include <numbers>

#include "bodies/pieces.h"
#include "bodies_masks.h"
#include "grid.h"

namespace sandfall::bodies {
namespace {

std::vector<ConvexPolygon> Box(int w, int h) {
  ConvexPolygon p;
  p.count = 4;
  p.v[0] = {0, 0};
  p.v[1] = {w, 0};
  p.v[2] = {w, h};
  p.v[3] = {0, h};
  return {p};
}

float Density(const std::string& material) {
  return sandfall::test::Materials()->Def(sandfall::test::Id(material)).density;
}

/// A world mask with kSolid where `solid(x, y)`.
Mask SolidWhere(int w, int h, const std::function<bool(int, int)>& solid) {
  Mask m(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) m.At(x, y) = solid(x, y) ? kSolid : 0;
  }
  return m;
}

std::vector<uint8_t> AllChanged(const PhysicsDef& def, int w, int h) {
  const int cw = (w + def.chunk_size - 1) / def.chunk_size;
  const int ch = (h + def.chunk_size - 1) / def.chunk_size;
  return std::vector<uint8_t>(static_cast<size_t>(cw) * ch, 1);
}

TEST(BodiesPhysics, ABodyFallsWithTheEnginesGravityAQuarterCellPerStepPerStep) {
  const PhysicsDef def;
  Physics physics(def, 64, 400);
  const int id = physics.AddBody(Box(4, 4), Density("wood"), {30.0f, 10.0f, 0.0f});
  const int n = 20;
  for (int i = 0; i < n; ++i) physics.Step();
  const BodyState s = physics.State(id);
  // Box2D's semi-implicit Euler: v_k = k g, x_n = g n (n + 1) / 2.
  EXPECT_NEAR(s.pose.y - 10.0f, 0.25f * n * (n + 1) / 2, 0.01f);
  EXPECT_NEAR(s.vy, 0.25f * n, 0.001f);
  EXPECT_FLOAT_EQ(s.pose.x, 30.0f);
  EXPECT_TRUE(s.awake);
}

TEST(BodiesPhysics, FastBodiesThinAndThickDoNotPassThroughAOneCellFloor) {
  // A one-cell line and a 10x10 block thrown down at 3 to 17 cells a step onto a floor one cell
  // thick: each stops on it (a body faster than a quarter of its thinnest width a step is swept
  // against the floor and arrives on it).
  const PhysicsDef def;
  const int w = 64, h = 128;
  for (const auto& [bw, bh] : {std::pair{8, 1}, std::pair{1, 8}, std::pair{10, 10}}) {
    for (const float speed : {3.0f, 6.0f, 9.0f, 17.0f}) {
      Physics physics(def, w, h);
      const Mask floor = SolidWhere(w, h, [](int, int y) { return y == 100; });
      physics.UpdateStatic(floor.View(), AllChanged(def, w, h));
      const int id =
          physics.AddBody(Box(bw, bh), Density("stone"), {28.0f, 40.0f, 0.0f}, 0.0f, speed);
      for (int i = 0; i < 120; ++i) physics.Step();
      const BodyState s = physics.State(id);
      EXPECT_LT(s.pose.y + static_cast<float>(bh), 100.5f)
          << bw << "x" << bh << " at " << speed << " cells a step";
    }
  }
}

TEST(BodiesPhysics, ABodySlidingFastOnTheFloorReachesAOneCellWallOnTimeAndStopsThere) {
  // Sliding on the floor at 8 cells a step towards a wall one cell thick: slowed for the step in
  // which it would reach the wall, it is given its speed back (the floor under it takes none), so
  // it is there when its speed says and does not pass through.
  PhysicsDef def;
  def.friction = 0.0f;
  const int w = 128, h = 64;
  const Mask world =
      SolidWhere(w, h, [](int x, int y) { return y >= 48 || (x == 100 && y >= 30); });
  Physics physics(def, w, h);
  physics.UpdateStatic(world.View(), AllChanged(def, w, h));
  const int id = physics.AddBody(Box(4, 4), Density("stone"), {10.0f, 43.0f, 0.0f});
  for (int i = 0; i < 20; ++i) physics.Step();  // lands on the floor
  ASSERT_NEAR(physics.State(id).pose.y + 4.0f, 48.0f, 0.25f);
  const float x0 = physics.State(id).pose.x;
  physics.SetVelocity(id, 8.0f, 0.0f, 0.0f);
  const int due = static_cast<int>(std::ceil((100.0f - 4.0f - x0) / 8.0f));
  for (int i = 0; i < due; ++i) physics.Step();
  EXPECT_GT(physics.State(id).pose.x + 4.0f, 99.0f) << "not at the wall after " << due << " steps";
  for (int i = 0; i < 60; ++i) physics.Step();
  EXPECT_LT(physics.State(id).pose.x + 4.0f, 100.5f);
}

TEST(BodiesPhysics, ABodyLandsFlatOnTheFloorAndFallsAsleep) {
  const PhysicsDef def;
  const int w = 64, h = 64;
  Physics physics(def, w, h);
  const Mask floor = SolidWhere(w, h, [](int, int y) { return y >= 56; });
  EXPECT_EQ(physics.UpdateStatic(floor.View(), AllChanged(def, w, h)), 1);
  const int id = physics.AddBody(Box(8, 4), Density("stone"), {20.0f, 10.0f, 0.0f});
  int asleep_at = -1;
  for (int i = 0; i < 400 && asleep_at < 0; ++i) {
    physics.Step();
    if (!physics.State(id).awake) asleep_at = i;
  }
  ASSERT_GE(asleep_at, 0) << "still awake after 400 steps";
  const BodyState s = physics.State(id);
  EXPECT_NEAR(s.pose.y + 4.0f, 56.0f, 0.3f);  // Box2D keeps a skin of a tenth of a cell a shape
  EXPECT_NEAR(s.pose.x, 20.0f, 0.05f);
  EXPECT_NEAR(s.pose.angle, 0.0f, 0.01f);
}

TEST(BodiesPhysics, ABodysMassFollowsItsMaterialsDensity) {
  Physics physics(PhysicsDef{}, 64, 64);
  const int wood = physics.AddBody(Box(10, 10), Density("wood"), {10.0f, 10.0f, 0.0f});
  const int ice = physics.AddBody(Box(10, 10), Density("ice"), {30.0f, 10.0f, 0.0f});
  EXPECT_NEAR(physics.Mass(wood), 0.700f * 1.0f, 1e-4f);  // 700 kg/m^3 over 1000, 1 m^2
  EXPECT_NEAR(physics.Mass(ice) / physics.Mass(wood), 917.0f / 700.0f, 1e-4f);
}

TEST(BodiesPhysics, OnlyChunksWhoseOutlineChangedAreRebuilt) {
  PhysicsDef def;
  const int w = 192, h = 128;  // 3 x 2 chunks; the floor is in the bottom three
  Mask world = SolidWhere(w, h, [](int, int y) { return y >= 120; });
  Physics physics(def, w, h);
  EXPECT_EQ(physics.UpdateStatic(world.View(), AllChanged(def, w, h)), 3);
  EXPECT_EQ(physics.StaticChains(0, 0), 0);
  EXPECT_EQ(physics.StaticChains(0, 1), 1);  // the floor's top, left side and bottom
  EXPECT_EQ(physics.StaticChains(1, 1), 2);  // its top, and its bottom along the world's edge

  std::vector<uint8_t> changed(6, 0);
  EXPECT_EQ(physics.UpdateStatic(world.View(), changed), 0);
  world.At(96, 120) = 0;  // a bite out of the middle chunk's floor
  EXPECT_EQ(physics.UpdateStatic(world.View(), changed), 0) << "nothing was flagged";
  changed[4] = 1;  // chunk (1, 1)
  EXPECT_EQ(physics.UpdateStatic(world.View(), changed), 1);
  EXPECT_EQ(physics.UpdateStatic(world.View(), changed), 0) << "already rebuilt";
  world.At(127, 120) = 0;  // at the seam: the neighbour's outline changes too
  EXPECT_EQ(physics.UpdateStatic(world.View(), changed), 2);
}

TEST(BodiesPhysics, ABodyAsleepOnAShelfFallsOnceTheShelfIsGoneAndItsChunkRebuilt) {
  const PhysicsDef def;
  const int w = 64, h = 128;
  Mask world = SolidWhere(w, h, [](int, int y) { return (y >= 60 && y < 64) || y >= 120; });
  Physics physics(def, w, h);
  physics.UpdateStatic(world.View(), AllChanged(def, w, h));
  const int id = physics.AddBody(Box(6, 6), Density("wood"), {29.0f, 40.0f, 0.0f});
  for (int i = 0; i < 300; ++i) physics.Step();
  ASSERT_FALSE(physics.State(id).awake);
  const float on_shelf = physics.State(id).pose.y;
  EXPECT_NEAR(on_shelf + 6.0f, 60.0f, 0.3f);

  for (int y = 60; y < 64; ++y) {
    for (int x = 0; x < w; ++x) world.At(x, y) = 0;  // the shelf burns away
  }
  for (int i = 0; i < 60; ++i) physics.Step();
  EXPECT_EQ(physics.State(id).pose.y, on_shelf) << "its outline was not rebuilt yet";

  std::vector<uint8_t> changed = {1, 0};
  EXPECT_EQ(physics.UpdateStatic(world.View(), changed), 1);
  EXPECT_TRUE(physics.State(id).awake);
  for (int i = 0; i < 300; ++i) physics.Step();
  EXPECT_NEAR(physics.State(id).pose.y + 6.0f, 120.0f, 0.3f);
}

TEST(BodiesPhysics, ABodySlidesOverChunkSeamsWithoutCatchingOnThem) {
  PhysicsDef def;
  def.friction = 0.0f;
  def.chunk_size = 16;
  const int w = 256, h = 64;
  const Mask world = SolidWhere(w, h, [](int, int y) { return y >= 48; });
  Physics physics(def, w, h);
  physics.UpdateStatic(world.View(), AllChanged(def, w, h));
  // Dropped from a cell above the floor (a body that has landed, not one put exactly at the
  // touching distance, which Box2D lets slip into its slop bit by bit), sliding right.
  const int id = physics.AddBody(Box(6, 3), Density("wood"), {4.0f, 42.0f, 0.0f}, 0.5f, 0.0f);
  for (int i = 0; i < 30; ++i) physics.Step();
  const float rest_y = physics.State(id).pose.y;
  float worst_dy = 0.0f, worst_angle = 0.0f;
  for (int i = 0; i < 300; ++i) {
    physics.Step();
    const BodyState s = physics.State(id);
    worst_dy = std::max(worst_dy, std::abs(s.pose.y - rest_y));
    worst_angle = std::max(worst_angle, std::abs(s.pose.angle));
  }
  const BodyState s = physics.State(id);
  EXPECT_GT(s.pose.x, 4.0f + 0.5f * 300);  // crossed nine seams or more at full speed
  // Its speed kept to within half a percent after nine seams or more (a body that caught on
  // one would stop or hop; stepped once a step, without sub-steps, it loses a few ten-thousandths).
  EXPECT_NEAR(s.vx, 0.5f, 0.0025f);
  EXPECT_LT(worst_dy, 0.01f);
  EXPECT_LT(worst_angle, 0.001f);
}

/// A slope from the top left down to the floor, a wall on the right, and a block of stone.
struct Tumble {
  std::vector<BodyState> states;  // one per step
};

Tumble RunTumble() {
  const PhysicsDef def;
  const int w = 160, h = 96;
  const Mask world =
      SolidWhere(w, h, [](int x, int y) { return y >= 88 || (x < 84 && y >= 30 + (7 * x) / 10); });
  Physics physics(def, w, h);
  physics.UpdateStatic(world.View(), AllChanged(def, w, h));
  Mask block(8, 8);
  for (auto& f : block.flags) f = kRigid;
  const int id = physics.AddBody(Decompose(block.View()), Density("stone"), {12.0f, 4.0f, 0.0f});
  Tumble t;
  for (int i = 0; i < 600; ++i) {
    physics.Step();
    t.states.push_back(physics.State(id));
  }
  return t;
}

TEST(BodiesPhysics, ABlockTumblesDownASlopeComesToRestAndSleepsTheSameWayEveryRun) {
  const Tumble a = RunTumble(), b = RunTumble();
  ASSERT_EQ(a.states.size(), b.states.size());
  for (size_t i = 0; i < a.states.size(); ++i) {
    const BodyState &p = a.states[i], &q = b.states[i];
    ASSERT_EQ(std::bit_cast<uint32_t>(p.pose.x), std::bit_cast<uint32_t>(q.pose.x)) << i;
    ASSERT_EQ(std::bit_cast<uint32_t>(p.pose.y), std::bit_cast<uint32_t>(q.pose.y)) << i;
    ASSERT_EQ(std::bit_cast<uint32_t>(p.pose.angle), std::bit_cast<uint32_t>(q.pose.angle)) << i;
    ASSERT_EQ(p.awake, q.awake) << i;
  }
  float turned = 0.0f;
  for (const BodyState& s : a.states) turned = std::max(turned, std::abs(s.pose.angle));
  EXPECT_GT(turned, 1.0f) << "it slid down instead of tumbling";
  const BodyState& end = a.states.back();
  EXPECT_FALSE(end.awake) << "not asleep after 600 steps";
  EXPECT_GT(end.pose.x, 40.0f);  // it left the top of the slope
  // At rest, the block's centre is some 4 cells above the floor (y = 88), and it rests on a face.
  const float c = std::cos(end.pose.angle), s = std::sin(end.pose.angle);
  const float centre_y = end.pose.y + s * 4.0f + c * 4.0f;
  EXPECT_NEAR(centre_y, 84.0f, 0.5f);
  const float quarter = std::numbers::pi_v<float> / 2;
  const float off_face = std::abs(end.pose.angle - quarter * std::round(end.pose.angle / quarter));
  EXPECT_LT(off_face, 0.02f);
  int first_asleep = -1;
  for (size_t i = 0; i < a.states.size(); ++i) {
    if (!a.states[i].awake && first_asleep < 0) first_asleep = static_cast<int>(i);
  }
  RecordProperty("asleep_at_step", first_asleep);
}

TEST(BodiesPhysics, ABeamWhoseSupportBurnsAwayFallsAndLandsWithItsCellsInTheOpen) {
  // A beam of wood on a wall pillar; the pillar's top burns away.
  const int w = 96, h = 64;
  Mask world(w, h);
  for (int y = 30; y < h; ++y) {
    for (int x = 40; x < 44; ++x) world.At(x, y) = kAnchor | kSolid;
  }
  for (int y = 26; y < 30; ++y) {
    for (int x = 20; x < 71; ++x) world.At(x, y) = kRigid;
  }
  ASSERT_EQ(FindPieces(world.View()).pieces.at(0).fate, Fate::kAnchored);
  for (int y = 30; y < 34; ++y) {
    for (int x = 40; x < 44; ++x) world.At(x, y) = 0;
  }
  const Pieces pieces = FindPieces(world.View());
  ASSERT_EQ(pieces.pieces.size(), 1u);
  const Piece& beam = pieces.pieces[0];
  ASSERT_EQ(beam.fate, Fate::kLoose);

  const PhysicsDef def;
  Physics physics(def, w, h);
  physics.UpdateStatic(world.View(), AllChanged(def, w, h));
  const Mask shape = PieceMask(beam);
  const Pose start{static_cast<float>(beam.x0), static_cast<float>(beam.y0), 0.0f};
  const int id = physics.AddBody(Decompose(shape.View()), Density("wood"), start);
  std::vector<Point> local;
  for (Point c : beam.cells) local.push_back({c.x - beam.x0, c.y - beam.y0});
  for (int i = 0; i < 600; ++i) physics.Step();
  const BodyState end = physics.State(id);
  const float c = std::cos(end.pose.angle), s = std::sin(end.pose.angle);
  const float half_w = 0.5f * static_cast<float>(beam.Width());
  const float half_h = 0.5f * static_cast<float>(beam.Height());
  const float centre_y = end.pose.y + s * half_w + c * half_h;
  EXPECT_GT(centre_y, start.y + half_h + 3.0f) << "it did not fall";
  EXPECT_FALSE(end.awake);
  const auto placed = PlaceCells(local, end.pose);
  ASSERT_EQ(placed.size(), beam.cells.size());
  int in_walls = 0, outside = 0;
  for (Point p : placed) {
    if (!world.View().Inside(p.x, p.y)) {
      ++outside;
    } else if (world.At(p.x, p.y) & kSolid) {
      ++in_walls;
    }
  }
  EXPECT_EQ(outside, 0);
  EXPECT_LE(in_walls, 2) << "the beam's cells land in the pillar";
}

}  // namespace
}  // namespace sandfall::bodies
