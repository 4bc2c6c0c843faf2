// Electricity: pulses along wires, what stops them, diodes, batteries, lamps, ignition at a
// distance, a loop that keeps a pulse going, and the same result however the step is run.
#include <gtest/gtest.h>

#include <climits>

#include "grid.h"

namespace sandfall::test {
namespace {

/// A world of `w` x 12 cells with a copper wire along row 5 from x0 to x1 (inclusive).
World Wire(int w, int x0, int x1) {
  World world = Empty(w, 12);
  Fill(world, x0, 5, x1, 5, "copper");
  return world;
}

/// Sparks the single cell (x, y) with the spark brush.
void SparkAt(World& world, int x, int y) {
  Brush dot;
  dot.radius = 0;
  ASSERT_EQ(world.Spark(x, y, dot), 1);
}

/// Whether any cell of row y from x0 to x1 holds charge.
bool AnyCharge(const World& world, int x0, int x1, int y) {
  for (int x = x0; x <= x1; ++x)
    if (world.ChargeAt(x, y) != Charge::kNone) return true;
  return false;
}

int64_t Pulses(const World& world) {
  int64_t n = 0;
  for (int y = 0; y < world.Height(); ++y)
    for (int x = 0; x < world.Width(); ++x) n += world.ChargeAt(x, y) == Charge::kPulse;
  return n;
}

}  // namespace

TEST(Electricity, APulseTravelsAHundredCellWireInNinetyNineSteps) {
  // One cell a step: the far end of a 100-cell wire takes the pulse 99 steps after the spark.
  World w = Wire(130, 10, 109);
  SparkAt(w, 10, 5);
  w.Step(98);
  EXPECT_EQ(w.ChargeAt(109, 5), Charge::kNone) << "not there a step early";
  EXPECT_EQ(w.ChargeAt(108, 5), Charge::kPulse);
  w.Step();
  EXPECT_EQ(w.ChargeAt(109, 5), Charge::kPulse);
}

TEST(Electricity, APulseRunsOneWayAndLeavesTheWireRestingBehindIt) {
  World w = Wire(130, 10, 109);
  SparkAt(w, 60, 5);  // in the middle: two pulses, one each way
  w.Step(20);
  EXPECT_EQ(w.ChargeAt(80, 5), Charge::kPulse);
  EXPECT_EQ(w.ChargeAt(40, 5), Charge::kPulse);
  EXPECT_EQ(w.ChargeAt(60, 5), Charge::kNone) << "the middle is ready again";
  EXPECT_EQ(w.ChargeAt(76, 5), Charge::kResting) << "just behind the pulse the wire rests";
  EXPECT_EQ(Pulses(w), 8) << "each pulse is four cells long";
  w.Step(80);
  EXPECT_FALSE(AnyCharge(w, 0, 129, 5)) << "both pulses ran off the ends; none came back";
}

TEST(Electricity, APulseDoesNotCrossAnInsulatorOrAOneCellGap) {
  for (const char* stop : {"insulator", "empty"}) {
    World w = Wire(130, 10, 109);
    Fill(w, 50, 5, 50, 5, stop);
    SparkAt(w, 10, 5);
    bool crossed = false, reached = false;
    for (int i = 0; i < 150; ++i) {
      w.Step();
      reached = reached || w.ChargeAt(49, 5) != Charge::kNone;
      crossed = crossed || AnyCharge(w, 51, 109, 5);
    }
    EXPECT_TRUE(reached) << stop;
    EXPECT_FALSE(crossed) << stop;
  }
}

TEST(Electricity, ADiodePassesOneWayAndBlocksTheOther) {
  auto reaches_the_end = [](const char* first, const char* second) {
    World w = Wire(80, 5, 70);
    Fill(w, 30, 5, 30, 5, first);
    Fill(w, 31, 5, 31, 5, second);
    SparkAt(w, 5, 5);
    bool reached = false;
    for (int i = 0; i < 100; ++i) {
      w.Step();
      reached = reached || w.ChargeAt(70, 5) != Charge::kNone;
    }
    return reached;
  };
  EXPECT_TRUE(reaches_the_end("pscn", "nscn")) << "from pscn into nscn";
  EXPECT_FALSE(reaches_the_end("nscn", "pscn")) << "never from nscn into pscn";
}

TEST(Electricity, ABatteryKeepsALampLit) {
  World w = Empty(60, 20);
  Fill(w, 2, 8, 4, 10, "battery");
  Fill(w, 5, 9, 40, 9, "copper");
  Fill(w, 41, 8, 44, 10, "lamp");
  w.Step(60);
  for (int i = 0; i < 120; ++i) {
    w.Step();
    for (int y = 8; y <= 10; ++y)
      for (int x = 41; x <= 44; ++x)
        ASSERT_NE(w.ChargeAt(x, y), Charge::kNone)
            << "lamp cell " << x << "," << y << " step " << i;
  }
  // Cut the wire: the lamp goes dark.
  Fill(w, 20, 9, 20, 9, "empty");
  w.Step(60);
  EXPECT_FALSE(AnyCharge(w, 41, 44, 9));
}

TEST(Electricity, ABatteryWarmsItsWire) {
  World w = Empty(60, 20);
  Fill(w, 2, 8, 4, 10, "battery");
  Fill(w, 5, 9, 40, 9, "copper");
  const float before = w.Temperature(20, 9);
  w.Step(600);
  EXPECT_GT(w.Temperature(20, 9), before + 5.0f);
}

TEST(Electricity, ASparkAtOneEndOfAWireSetsOffGunpowderAtTheOther) {
  World w = Empty(110, 40);
  Walls(w);
  Fill(w, 1, 31, 108, 38, "wall");
  Fill(w, 5, 30, 84, 30, "copper");
  Fill(w, 85, 24, 98, 30, "gunpowder");
  const int64_t powder = Count(w, "gunpowder");
  w.Step(30);
  Fill(w, 4, 30, 4, 30, "spark");
  w.Step(60);
  EXPECT_EQ(Count(w, "gunpowder"), powder) << "the pulse is still on its way";
  w.Step(60);
  EXPECT_LT(Count(w, "gunpowder"), powder / 2) << "it arrived and set the charge off";
}

TEST(Electricity, AWireLoopWithADiodeKeepsAPulseCirculating) {
  World w = Empty(40, 30);
  Fill(w, 5, 5, 30, 5, "copper");
  Fill(w, 5, 20, 30, 20, "copper");
  Fill(w, 5, 5, 5, 20, "copper");
  Fill(w, 30, 5, 30, 20, "copper");
  Fill(w, 15, 5, 15, 5, "pscn");
  Fill(w, 16, 5, 16, 5, "nscn");
  // Sparked just past the diode: the pulse that goes left dies at once, at the diode's closed
  // side; the one that goes right goes round and round (two pulses on one ring would meet
  // and stop each other).
  SparkAt(w, 17, 5);
  w.Step(200);
  for (int i = 0; i < 600; ++i) {
    w.Step();
    const int64_t n = Pulses(w);
    ASSERT_GE(n, 1) << "step " << i;
    ASSERT_LE(n, 6) << "one pulse, not a flood, step " << i;
  }
}

TEST(Electricity, SaltWaterCarriesAPulseAndFreshWaterBarely) {
  auto charged = [](const char* liquid) {
    World w = Empty(60, 20);
    Walls(w);
    Fill(w, 1, 10, 58, 18, liquid);
    w.Step(200);  // settle
    Fill(w, 2, 2, 4, 4, "battery");
    Fill(w, 5, 3, 5, 9, "copper");
    int64_t n = 0;
    for (int i = 0; i < 120; ++i) {
      w.Step();
      for (int x = 40; x < 58; ++x) n += w.ChargeAt(x, 15) != Charge::kNone;
    }
    return n;
  };
  const int64_t salt = charged("saltwater"), fresh = charged("water");
  EXPECT_GT(salt, 200);
  EXPECT_LT(fresh * 4, salt);
}

TEST(Electricity, AFallingDropOfSaltWaterTakesItsPulseWithIt) {
  World w = Empty(20, 60);
  Walls(w);
  w.Step(5);  // a world with no charge in it: the steps have stopped looking for any
  Fill(w, 10, 5, 10, 5, "saltwater");
  w.Step();  // the drop is falling
  int y = 0;
  for (int i = 1; i < 59; ++i)
    if (w.At(10, i).material == Id("saltwater")) y = i;
  ASSERT_GT(y, 5);
  SparkAt(w, 10, y);
  w.Step(3);
  int now = 0;
  for (int i = 1; i < 59; ++i)
    if (w.At(10, i).material == Id("saltwater")) now = i;
  ASSERT_GT(now, y + 1) << "it fell on";
  EXPECT_EQ(w.ChargeAt(10, now), Charge::kPulse) << "the pulse went down with the drop";
  EXPECT_FALSE(AnyCharge(w, 1, 18, y)) << "and left nothing where it was sparked";
}

TEST(Electricity, APscnPulseTurnsASwitchOnAndAnNscnPulseTurnsItOff) {
  World w = Wire(80, 5, 70);
  Fill(w, 30, 5, 30, 5, "switch");
  Fill(w, 2, 4, 4, 6, "battery");
  w.Step(120);
  EXPECT_FALSE(AnyCharge(w, 31, 70, 5)) << "off: nothing passes";
  // A control wire: a spark into pscn just above the switch.
  Fill(w, 30, 3, 30, 4, "pscn");
  SparkAt(w, 30, 3);
  w.Step(3);
  Fill(w, 30, 3, 30, 4, "empty");
  EXPECT_EQ(Count(w, "switch_on"), 1);
  w.Step(120);
  EXPECT_TRUE(AnyCharge(w, 60, 70, 5)) << "on: the battery's current passes";
  Fill(w, 30, 3, 30, 4, "nscn");
  SparkAt(w, 30, 3);
  w.Step(3);
  Fill(w, 30, 3, 30, 4, "empty");
  EXPECT_EQ(Count(w, "switch"), 1);
  w.Step(60);
  EXPECT_FALSE(AnyCharge(w, 31, 70, 5)) << "off again";
}

TEST(Electricity, ASwitchWithItsControlsBesideItHoldsOnAndOffUnderTheCurrent) {
  // Battery -> copper -> switch -> copper, the pscn over the switch and the nscn under it left
  // in place: the current through the switch reaches neither, so it never flips it.
  World w = Wire(80, 5, 70);
  Fill(w, 29, 5, 31, 5, "switch_on");
  Fill(w, 2, 4, 4, 6, "battery");
  Fill(w, 30, 4, 30, 4, "pscn");
  Fill(w, 30, 6, 30, 6, "nscn");
  for (int s = 0; s < 600; ++s) {
    w.Step();
    ASSERT_EQ(Count(w, "switch_on"), 3) << "still on at step " << s + 1;
  }
  EXPECT_TRUE(AnyCharge(w, 60, 70, 5)) << "on: the current passes";
  SparkAt(w, 30, 6);  // the nscn: off
  w.Step(3);
  EXPECT_EQ(Count(w, "switch"), 3);
  w.Step(300);
  EXPECT_EQ(Count(w, "switch"), 3) << "and stays off";
  EXPECT_FALSE(AnyCharge(w, 32, 70, 5));
  SparkAt(w, 30, 4);  // the pscn: on again
  w.Step(300);
  EXPECT_EQ(Count(w, "switch_on"), 3);
  EXPECT_TRUE(AnyCharge(w, 60, 70, 5));
}

TEST(Electricity, SleepingThreadsAndFastPathsChangeNothing) {
  auto make = [](bool sleep, int threads, bool fast) {
    WorldDef def = DefaultWorldDef();
    def.width = 300, def.height = 120, def.sleep = sleep, def.threads = threads;
    def.fast_paths = fast;
    def.materials = Materials();
    World w(def);
    Walls(w);
    Fill(w, 1, 100, 298, 118, "saltwater");
    Fill(w, 10, 10, 12, 12, "battery");
    Fill(w, 13, 11, 280, 11, "copper");
    Fill(w, 280, 12, 280, 99, "copper");
    Fill(w, 200, 40, 240, 60, "copper");
    Fill(w, 100, 50, 150, 50, "copper");
    Fill(w, 151, 40, 170, 60, "gunpowder");
    Fill(w, 60, 60, 80, 60, "water");
    return w;
  };
  World a = make(true, 1, true), b = make(false, 1, true), c = make(true, 3, true),
        d = make(true, 1, false);
  Brush dot;
  dot.radius = 0;
  for (World* w : {&a, &b, &c, &d}) w->Spark(100, 50, dot);
  for (int i = 0; i < 300; ++i) {
    for (World* w : {&a, &b, &c, &d}) w->Step();
    ASSERT_EQ(a.Hash(), b.Hash()) << "sleeping, step " << i;
    ASSERT_EQ(a.Hash(), c.Hash()) << "threads, step " << i;
    ASSERT_EQ(a.Hash(), d.Hash()) << "fast paths, step " << i;
  }
  EXPECT_GT(a.LastStepStats().charges, 0);
}

TEST(Electricity, AChargedWorldRestoredFromItsLayersGoesOnTheSame) {
  auto make = [] {
    World w = Empty(60, 20);
    Fill(w, 2, 8, 4, 10, "battery");
    Fill(w, 5, 9, 40, 9, "copper");
    Fill(w, 41, 8, 44, 10, "lamp");
    return w;
  };
  World a = make();
  a.Step(37);
  World b = make();
  std::vector<Cell> cells;
  for (int y = 0; y < a.Height(); ++y) {
    const auto row = a.Cells().Row(y);
    cells.insert(cells.end(), row.begin(), row.end());
  }
  b.Restore(cells, a.StepCount(), a.Edits());
  for (const LayerView& layer : a.Layers()) {
    if (layer.name == "cells") continue;
    std::vector<uint8_t> bytes;
    for (int y = 0; y < layer.height; ++y) {
      const auto row = layer.Row(y);
      bytes.insert(bytes.end(), row.begin(), row.end());
    }
    b.RestoreLayer(layer.name, bytes);
  }
  EXPECT_NE(b.ChargeAt(20, 9), Charge::kNone) << "the pulses came along";
  a.Step(100);
  b.Step(100);
  EXPECT_EQ(a.Hash(), b.Hash());
}

TEST(Electricity, ASparkAtTheFarthestCoordinatesSparksNothingAndOverflowsNothing) {
  // INT_MAX with a radius of 1024 overflowed (cy + r).
  World w = Wire(40, 0, 39);
  Brush wide;
  wide.radius = 1024;
  for (const int far : {INT_MAX, INT_MIN}) {
    EXPECT_EQ(w.Spark(far, far, wide), 0);
    EXPECT_EQ(w.Spark(far, 5, wide), 0);
    EXPECT_EQ(w.Spark(20, far, wide), 0);
  }
  wide.radius = INT_MAX;  // the largest brush: as wide as the largest world
  EXPECT_EQ(w.Spark(20, 5, wide), 40);
}

}  // namespace sandfall::test
