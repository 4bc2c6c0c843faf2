// The air in the world: fans blow smoke, blasts press the air and break glass, and neither
// sleeping nor the thread count changes what the air does.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "grid.h"

namespace sandfall::test {
namespace {

/// Mean x of the cells of a material, or -1 if there are none.
double MeanX(const World& w, const std::string& material) {
  const int id = Id(material);
  double sum = 0.0;
  int64_t n = 0;
  for (int y = 0; y < w.Height(); ++y)
    for (int x = 0; x < w.Width(); ++x)
      if (w.At(x, y).material == id) sum += x, ++n;
  return n == 0 ? -1.0 : sum / static_cast<double>(n);
}

/// Cells of a material within the rectangle (inclusive).
int64_t CountIn(const World& w, const std::string& material, int x0, int y0, int x1, int y1) {
  const int id = Id(material);
  int64_t n = 0;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) n += w.At(x, y).material == id ? 1 : 0;
  return n;
}

/// Mean pressure over the air cells wholly inside the rectangle of world cells (inclusive).
double MeanPressure(const World& w, int x0, int y0, int x1, int y1) {
  double sum = 0.0;
  int n = 0;
  for (int y = (y0 + kAirCell - 1) / kAirCell * kAirCell; y + kAirCell - 1 <= y1; y += kAirCell)
    for (int x = (x0 + kAirCell - 1) / kAirCell * kAirCell; x + kAirCell - 1 <= x1; x += kAirCell)
      sum += w.AirAt(x, y).pressure, ++n;
  return n == 0 ? 0.0 : sum / n;
}

/// A column of fans blowing right, and a cloud of smoke beside it; the same without the fans.
/// No walls: the air leaves through the world's open edge, so the wind blows on.
World Breeze(bool fans, uint64_t seed = 3, int threads = 1, bool sleep = true) {
  World w = Empty(256, 128, seed, sleep, threads);
  Brush right;
  right.radius = 0, right.direction = 2;
  if (fans)
    for (int y = 40; y <= 90; ++y)
      w.Paint(20, y, Id("fan"), right), w.Paint(21, y, Id("fan"), right);
  Fill(w, 30, 50, 50, 80, "smoke");
  return w;
}

/// A walled pool of water 40 cells deep across a 256x128 world; with `wind`, a steady breeze
/// of 0.8 cells per step blown over its surface every step (the wind brush held still).
World Pool(bool wind, int steps, int threads = 1) {
  World w = Empty(256, 128, 3, true, threads);
  Walls(w);
  Fill(w, 1, 84, 254, 126, "water");
  for (int i = 0; i < steps; ++i) {
    if (wind)
      for (int x = 16; x < 240; x += 16) w.Blow(x, 76, 0.8f, 0.0f, 8);
    w.Step();
  }
  return w;
}

/// Mean height of the water's surface over columns x0..x1 (rows above the floor at y 127).
double SurfaceHeight(const World& w, int x0, int x1) {
  double sum = 0.0;
  for (int x = x0; x <= x1; ++x) {
    int y = 0;
    while (y < w.Height() - 1 && w.At(x, y).material != Id("water")) ++y;
    sum += w.Height() - 1 - y;
  }
  return sum / (x1 - x0 + 1);
}

/// A charge of gunpowder around (x, y), set off by heat at its middle.
void Charge(World& w, int x, int y) {
  Fill(w, x - 4, y - 3, x + 4, y + 3, "gunpowder");
  w.SetTemperature(x, y, 400.0f);
}

}  // namespace

TEST(AirPass, StillAirChangesNothingAndSleeps) {
  World w = Empty(128, 128);
  Walls(w);
  Fill(w, 30, 30, 60, 60, "sand");
  w.Step(100);
  EXPECT_TRUE(w.AirStill());
  EXPECT_EQ(w.LastStepStats().air_chunks_awake, 0);
}

TEST(AirPass, SmokeDriftsDownwindOfAFan) {
  World blown = Breeze(true), calm = Breeze(false);
  const double start = MeanX(blown, "smoke");
  blown.Step(150), calm.Step(150);
  EXPECT_GT(MeanX(blown, "smoke"), start + 25.0) << "blown along";
  EXPECT_LT(MeanX(calm, "smoke"), start + 8.0) << "without the fans it only rises and spreads";
  EXPECT_GT(blown.AirAt(60, 65).wind_x, 0.2f) << "the wind blows right";
}

TEST(AirPass, AFanPaintedAnotherWayBlowsThatWay) {
  World w = Empty(128, 128);
  Walls(w);
  Brush up;
  up.radius = 3, up.direction = 0;
  w.Paint(64, 100, Id("fan"), up);
  w.Step(120);
  EXPECT_LT(w.AirAt(64, 80).wind_y, -0.2f) << "upward";
  EXPECT_LT(std::abs(w.AirAt(64, 80).wind_x), std::abs(w.AirAt(64, 80).wind_y));
}

TEST(AirPass, ABlastInAClosedBoxRaisesItsPressureWhichThenEvensOut) {
  World w = Empty(256, 160, 5);
  Walls(w);
  // The box, walls 4 cells thick: its inside is (104..183, 44..115).
  Fill(w, 100, 40, 187, 43, "wall"), Fill(w, 100, 116, 187, 119, "wall");
  Fill(w, 100, 40, 103, 119, "wall"), Fill(w, 184, 40, 187, 119, "wall");
  Charge(w, 120, 100);
  w.Step(60);
  const double inside = MeanPressure(w, 104, 44, 183, 115);
  EXPECT_GT(inside, 0.5) << "the blast's gas fills the box";
  EXPECT_EQ(MeanPressure(w, 0, 0, 96, 160), 0.0) << "and none leaks out";
  w.Step(900);
  const double later = MeanPressure(w, 104, 44, 183, 115);
  EXPECT_GT(later, 0.05) << "it stays in, but for the small losses";
  for (int y = 48; y <= 108; y += 12)
    for (int x = 108; x <= 176; x += 12)
      EXPECT_NEAR(w.AirAt(x, y).pressure, later, 0.25 * later) << "even at " << x << "," << y;
}

TEST(AirPass, ALidThatFellOnABoxWhileTheAirWasStillHoldsInABlastSetOffAfter) {
  // The same box without its top wall; a wooden lid dropped as a body lands on its rim. The air
  // was still all the while it fell: what blocks the air where it came to rest is read once the
  // blast stirs the air, and the gas stays in as under a wall.
  World w = EmptyWithBodies(256, 160);
  Walls(w);
  Fill(w, 100, 116, 187, 119, "wall");
  Fill(w, 100, 40, 103, 119, "wall"), Fill(w, 184, 40, 187, 119, "wall");
  Brush lid;
  lid.body = true, lid.square = true, lid.radius = 0;
  w.PaintRect(100, 16, 187, 19, Id("wood"), lid);
  w.Step(200);
  ASSERT_EQ(w.Bodies().size(), 1u);
  EXPECT_EQ(CountIn(w, "wood", 100, 36, 187, 39), 88 * 4) << "the lid rests on the rim";
  EXPECT_EQ(MeanPressure(w, 0, 0, 255, 159), 0.0) << "and the air is still";
  Charge(w, 120, 100);
  w.Step(60);
  EXPECT_GT(MeanPressure(w, 104, 40, 183, 115), 0.5) << "the blast's gas fills the box";
  EXPECT_EQ(MeanPressure(w, 0, 0, 255, 31), 0.0) << "and none leaks out above the lid";
}

TEST(AirPass, GlassShattersNearABlastButNotFarAway) {
  World w = Empty(384, 128, 9);
  Walls(w);
  Fill(w, 1, 100, 382, 126, "stone");
  Charge(w, 40, 95);
  Fill(w, 60, 60, 61, 99, "glass");    // 20 cells from the charge
  Fill(w, 330, 60, 331, 99, "glass");  // 290 cells away
  w.Step(240);
  EXPECT_GT(Count(w, "broken_glass"), 20) << "the near pane shatters";
  EXPECT_LT(CountIn(w, "glass", 50, 40, 70, 99), 40) << "most of it";
  EXPECT_EQ(CountIn(w, "glass", 320, 40, 340, 99), 80) << "the far one stands";
}

TEST(AirPass, SleepingAndThreadCountChangeNothing) {
  auto scene = [](int threads, bool sleep) {
    World w = Breeze(true, 11, threads, sleep);
    Charge(w, 200, 100);
    Fill(w, 150, 110, 220, 126, "ash");
    Fill(w, 230, 60, 231, 100, "glass");
    Fill(w, 60, 100, 140, 126, "water");  // a pool the wind ruffles, and which blocks the air
    return w;
  };
  World reference = scene(1, true), threaded = scene(4, true), awake = scene(1, false);
  for (int step = 0; step < 300; ++step) {
    reference.Step(), threaded.Step(), awake.Step();
    ASSERT_EQ(reference.Hash(), threaded.Hash()) << "threads, step " << step;
    ASSERT_EQ(reference.Hash(), awake.Hash()) << "sleeping, step " << step;
  }
  EXPECT_FALSE(reference.AirStill()) << "the air was stirred";
}

TEST(AirPass, GrainsInFlightDragTheAirAlong) {
  World w = Empty(128, 64);
  // A row of grains thrown rightward (a flight's velocity is kept in the cell: see Cell::timer).
  for (int x = 10; x < 20; ++x) {
    Cell grain = w.At(x, 30);
    grain.material = static_cast<uint8_t>(Id("sand"));
    grain.timer = 128 - 4;    // a little upward
    grain.SetSpeed(32 + 20);  // 5 cells per step to the right
    w.SetCell(x, 30, grain);
  }
  w.Step(4);
  EXPECT_GT(w.AirAt(24, 30).wind_x, 0.01f) << "the air they flew through moves their way";
  EXPECT_EQ(w.AirAt(100, 10).wind_x, 0.0f) << "and the air far off is still";
}

TEST(AirPass, AWindBrushBlowsTheAir) {
  World w = Empty(128, 128);
  EXPECT_GT(w.Blow(64, 64, 3.0f, 0.0f, 8), 0);
  EXPECT_FALSE(w.AirStill());
  w.Step();
  EXPECT_GT(w.AirAt(64, 64).wind_x, 0.5f);
}

TEST(AirPass, WindOverAPoolPilesTheWaterUpDownwindAndAStillPoolStaysLevel) {
  const World blown = Pool(true, 600), still = Pool(false, 600);
  const double upwind = SurfaceHeight(blown, 8, 56), downwind = SurfaceHeight(blown, 200, 248);
  EXPECT_GT(downwind, upwind + 3.0) << "the surface slopes up downwind";
  EXPECT_EQ(Count(blown, "water"), Count(still, "water")) << "no water made or lost";
  EXPECT_NEAR(SurfaceHeight(still, 8, 56), SurfaceHeight(still, 200, 248), 0.5) << "level";
  EXPECT_EQ(Pool(true, 300, 1).Hash(), Pool(true, 300, 2).Hash()) << "the threads change nothing";
}

TEST(AirPass, ThePoolBoundsTheAirSoTheWindOfAFanRunsDownwindAlongItsSurface) {
  World w = Empty(256, 128, 3);
  Walls(w);
  Fill(w, 1, 84, 254, 126, "water");
  Brush right;
  right.radius = 0, right.direction = 2;
  for (int y = 60; y <= 82; ++y) w.Paint(20, y, Id("fan"), right), w.Paint(21, y, Id("fan"), right);
  w.Step(300);
  EXPECT_TRUE(w.AirAt(60, 100).blocked) << "the air under the surface is water";
  for (int x = 24; x <= 48; x += 4)
    EXPECT_GT(w.AirAt(x, 82).wind_x, 0.1f) << "over the surface, no eddy blows back, at " << x;
}

TEST(AirPass, AFanInTheSameAirCellsAsAWallStillBlows) {
  World w = Empty(128, 128);
  Brush right;
  right.radius = 0, right.direction = 2;
  // The wall fills x 56..61 and the fans 62..63: the air cells of x 60..63 hold both.
  Fill(w, 56, 40, 61, 90, "wall");
  for (int y = 50; y <= 80; ++y) w.Paint(62, y, Id("fan"), right), w.Paint(63, y, Id("fan"), right);
  w.Step(120);
  EXPECT_FALSE(w.AirAt(62, 64).blocked) << "the fans open their air cells";
  // With the wall at their back they draw air in only around their ends: they blow, if weakly.
  EXPECT_GT(w.AirAt(66, 64).wind_x, 0.2f) << "and blow";
}

TEST(AirPass, LiftedAshDriftsAsACloudThatSpreadsUpAndDownAndSettlesOnceTheWindDrops) {
  World w = Empty(384, 160, 5);
  Walls(w);
  Fill(w, 1, 140, 382, 158, "stone");
  Fill(w, 30, 120, 70, 139, "ash");
  const int64_t ash = Count(w, "ash");
  int highest = 160, rows = 0;
  for (int step = 0; step < 300; ++step) {
    for (int y = 112; y <= 136; y += 8) w.Blow(24, y, 1.5f, 0.0f, 6);  // a gale from the left, held
    w.Step();
    // The ash blown off the heap: how high it flies, and over how many rows it is spread.
    int top = 160, bottom = 0;
    for (int y = 0; y < 140; ++y)
      for (int x = 80; x < 383; ++x)
        if (w.At(x, y).material == Id("ash")) top = std::min(top, y), bottom = std::max(bottom, y);
    highest = std::min(highest, top);
    rows = std::max(rows, bottom - top + 1);
  }
  EXPECT_LT(highest, 115) << "it rises well above the heap's foot";
  EXPECT_GT(rows, 25) << "a cloud over many rows, not a sheet along the ground";
  EXPECT_GT(CountIn(w, "ash", 120, 0, 382, 139), 100) << "carried far downwind";
  w.Step(600);
  EXPECT_EQ(Count(w, "ash"), ash);
  int64_t aloft = 0;
  for (int y = 0; y < 139; ++y)
    for (int x = 1; x < 383; ++x)
      aloft += w.At(x, y).material == Id("ash") && w.At(x, y + 1).material == 0 ? 1 : 0;
  EXPECT_EQ(aloft, 0) << "once the wind has dropped, it has all come down";
}

}  // namespace sandfall::test
