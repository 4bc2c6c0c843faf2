// The air in the world: fans blow smoke, blasts press the air and break glass, and neither
// sleeping nor the thread count changes what the air does.
#include <gtest/gtest.h>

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

}  // namespace sandfall::test
