// Heat and what it does: conduction that keeps the total, phase changes, ignition, and the
// materials built on them, each shown the way a player would see it.
#include <gtest/gtest.h>

#include <cmath>

#include "grid.h"

namespace sandfall::test {
namespace {

/// Sets every cell of the rectangle (inclusive) to a temperature.
void Warm(World& w, int x0, int y0, int x1, int y1, float celsius) {
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) w.SetTemperature(x, y, celsius);
}

/// The highest row (smallest y) holding the material, or the height if none does.
int Top(const World& w, const std::string& material) {
  const int id = Id(material);
  for (int y = 0; y < w.Height(); ++y)
    for (int x = 0; x < w.Width(); ++x)
      if (w.At(x, y).material == id) return y;
  return w.Height();
}

}  // namespace

TEST(Heat, NewParticlesTakeTheirMaterialsTemperature) {
  World w = Empty(8, 8);
  EXPECT_EQ(w.Temperature(3, 3), 22.0f) << "air";
  w.Set(1, 1, Id("lava"));
  w.Set(2, 1, Id("ice"));
  EXPECT_EQ(w.Temperature(1, 1), 1200.0f);
  EXPECT_EQ(w.Temperature(2, 1), -15.0f);
}

TEST(Heat, AClosedBoxKeepsItsTotalHeat) {
  // Stone, metal, water and air at uneven temperatures inside insulating walls, everything
  // moving: heat flows and is carried, but none is made or lost. (With the air sealed in: the
  // built-in air gives heat to the open air outside, its ambient_rate.)
  std::vector<MaterialDef> defs(Materials()->Defs().begin(), Materials()->Defs().end());
  defs[0].ambient_rate = 0.0f;
  std::vector<ReactionDef> reactions(Materials()->Reactions().begin(),
                                     Materials()->Reactions().end());
  WorldDef def = DefaultWorldDef();
  def.width = def.height = 64, def.seed = 5;
  def.materials = std::make_shared<MaterialTable>(std::move(defs), std::move(reactions));
  World w(def);
  Walls(w);
  Fill(w, 1, 40, 62, 62, "water");
  Fill(w, 1, 10, 30, 20, "stone");
  Fill(w, 34, 30, 60, 33, "metal");
  uint64_t r = 12345;
  for (int y = 1; y < 63; ++y)
    for (int x = 1; x < 63; ++x) {
      r = r * 6364136223846793005ULL + 1442695040888963407ULL;
      w.SetTemperature(x, y, 5.0f + static_cast<float>((r >> 33) % 90));
    }
  const double before = w.TotalHeat();
  w.Step(2000);
  EXPECT_NEAR(w.TotalHeat(), before, std::abs(before) * 1e-4);
  EXPECT_EQ(Count(w, "steam") + Count(w, "ice"), 0) << "no phase changed";
}

TEST(Heat, TheOpenAirCarriesHeatAway) {
  // Hot air left alone cools back to the air's 22 C within seconds, and then rests: the world
  // goes back to sleep.
  World w = Empty(64, 64);
  Walls(w);
  Warm(w, 20, 20, 43, 43, 400.0f);
  w.Step(600);
  EXPECT_EQ(w.Temperature(32, 32), 22.0f);
  EXPECT_EQ(w.LastStepStats().chunks_awake, 0);
}

TEST(Heat, AHotSpotSpreadsFasterInMetalThanInStone) {
  auto spread = [](const std::string& material) {
    // A bar one cell high between walls, so that even stone (a powder) lies still.
    World w = Empty(61, 3);
    Walls(w);
    Fill(w, 1, 1, 59, 1, material);
    w.SetTemperature(30, 1, 1000.0f);
    w.Step(300);
    return w.Temperature(38, 1) - 22.0f;
  };
  const float metal = spread("metal"), stone = spread("stone");
  EXPECT_GT(metal, 5.0f);
  EXPECT_GT(metal, 3.0f * stone) << "metal " << metal << ", stone " << stone;
}

TEST(Heat, WaterOverAFireBoilsAwayAsSteamButNotAtOnce) {
  // A metal pot of water over a bed of burning coal.
  World w = Empty(40, 40, 3);
  Walls(w);
  Fill(w, 5, 34, 34, 38, "coal");
  Warm(w, 5, 34, 34, 34, 500.0f);  // the top of the bed is alight
  Fill(w, 4, 29, 35, 29, "metal");
  Fill(w, 4, 18, 4, 28, "metal");
  Fill(w, 35, 18, 35, 28, "metal");
  Fill(w, 5, 20, 34, 28, "water");
  const int64_t water = Count(w, "water");
  w.Step(120);
  EXPECT_GT(Count(w, "water"), water * 9 / 10) << "a pot takes time to boil";
  int64_t steam = 0;
  for (int i = 0; i < 60 && Count(w, "water") > water / 2; ++i) {
    w.Step(100);
    steam = std::max(steam, Count(w, "steam"));
  }
  EXPECT_LE(Count(w, "water"), water / 2) << "the loop above stops once half is gone";
  EXPECT_GT(steam, 0);
}

TEST(Heat, SteamUnderAColdCeilingCondensesAndRainsBack) {
  World w = Empty(40, 40);
  Walls(w);
  Fill(w, 1, 1, 38, 1, "cooler");
  Fill(w, 5, 30, 34, 37, "steam");
  const int64_t steam = Count(w, "steam");
  w.Step(3000);
  EXPECT_LT(Count(w, "steam"), steam / 10);
  EXPECT_GT(Count(w, "water") + Count(w, "ice"), steam / 2);
  EXPECT_GT(Top(w, "water"), 20) << "the water fell back down";
}

TEST(Heat, LavaPouredIntoWaterMakesStoneAndSteam) {
  World w = Empty(50, 50);
  Walls(w);
  Fill(w, 1, 30, 48, 48, "water");
  Fill(w, 18, 5, 30, 15, "lava");
  int64_t steam = 0;
  for (int i = 0; i < 600; ++i) {
    w.Step();
    steam = std::max(steam, Count(w, "steam"));
  }
  EXPECT_GT(Count(w, "stone"), 60);
  EXPECT_GT(steam, 5);
  EXPECT_LT(Count(w, "lava"), 20);
}

TEST(Heat, IceBesideLavaMelts) {
  World w = Empty(30, 30);
  Walls(w);
  Fill(w, 1, 20, 28, 28, "ice");
  Fill(w, 8, 10, 20, 19, "lava");
  const int64_t ice = Count(w, "ice");
  w.Step(600);
  EXPECT_LT(Count(w, "ice"), ice - 30);
  EXPECT_GT(Count(w, "water") + Count(w, "steam"), 0);
}

TEST(Heat, IceChillsWaterUntilItFreezes) {
  World w = Empty(20, 20);
  Walls(w);
  Fill(w, 1, 10, 18, 18, "water");
  Fill(w, 1, 1, 18, 9, "cooler");
  w.Step(3000);
  EXPECT_GT(Count(w, "ice"), 20);
}

TEST(Heat, SnowMeltsInWarmAir) {
  World w = Empty(20, 20);
  Walls(w);
  Fill(w, 1, 14, 18, 17, "snow");
  Fill(w, 1, 18, 18, 18, "heater");
  const int64_t snow = Count(w, "snow");
  w.Step(3000);
  EXPECT_LT(Count(w, "snow"), snow / 2);
  EXPECT_GT(Count(w, "water") + Count(w, "steam"), 0);
}

TEST(Heat, OilWarmedPastItsIgnitionPointCatchesFireWithoutASpark) {
  auto burns = [](const std::string& floor, float hold) {
    World w = Empty(30, 20);
    Walls(w);
    Fill(w, 1, 18, 28, 18, floor);
    Fill(w, 1, 16, 28, 17, "oil");
    if (hold > 0) Warm(w, 1, 16, 28, 17, hold);
    int64_t seen = 0;
    for (int i = 0; i < 1500; ++i) {
      w.Step();
      seen = std::max(seen, Burning(w) + Count(w, "fire"));
    }
    return seen;
  };
  EXPECT_EQ(burns("wall", 200.0f), 0) << "200 C is below oil's 260";
  EXPECT_GT(burns("wall", 300.0f), 0);
  EXPECT_GT(burns("heater", 0.0f), 0) << "a 400 C heater sets oil alight";
}

TEST(Heat, WoodCatchesFireFromLavaAndBurnsIntoAsh) {
  // Lava tipped on a block of wood: the wood under it smoulders, and where the air reaches it,
  // at the lava's edges, it burns, a tenth of it into ash.
  World w = Empty(60, 30);
  Walls(w);
  Fill(w, 5, 20, 24, 28, "wood");
  Fill(w, 10, 10, 18, 19, "lava");
  int64_t burning = 0;
  for (int i = 0; i < 4000; ++i) {
    w.Step();
    burning = std::max(burning, Burning(w));
  }
  EXPECT_GT(burning, 0);
  EXPECT_GT(Count(w, "ash"), 0);
}

TEST(Heat, SandMeltsIntoGlass) {
  World w = Empty(20, 20);
  Walls(w);
  Fill(w, 5, 15, 14, 18, "sand");
  Warm(w, 5, 15, 14, 18, 1100.0f);
  w.Step(2);
  EXPECT_EQ(Count(w, "sand"), 0);
  EXPECT_EQ(Count(w, "glass"), 40);
}

TEST(Heat, StoneMeltsIntoLavaAndLavaSetsIntoStone) {
  World w = Empty(20, 20);
  Walls(w);
  Fill(w, 5, 15, 14, 18, "stone");
  Warm(w, 5, 15, 14, 18, 1300.0f);
  w.Step(1);
  EXPECT_EQ(Count(w, "lava"), 40);
  Warm(w, 1, 1, 18, 18, 700.0f);
  w.Step(1);
  EXPECT_EQ(Count(w, "stone"), 40);
}

TEST(Heat, HeatersAndCoolersHoldTheirTemperature) {
  World w = Empty(20, 20);
  Walls(w);
  Fill(w, 1, 18, 18, 18, "heater");
  Fill(w, 1, 1, 18, 1, "cooler");
  Fill(w, 1, 10, 18, 17, "water");
  w.Step(500);
  EXPECT_EQ(w.Temperature(5, 18), 400.0f);
  EXPECT_EQ(w.Temperature(5, 1), -60.0f);
  EXPECT_GT(w.Temperature(5, 17), 22.0f) << "the water above the heater warmed";
}

TEST(Heat, ASettledWorldOfEvenTemperatureSleeps) {
  World w = Empty(128, 128);
  Walls(w);
  Fill(w, 1, 100, 126, 126, "water");
  Fill(w, 20, 60, 40, 70, "metal");
  w.SetTemperature(30, 65, 90.0f);  // heat that spreads and evens out
  w.Step(6000);
  w.Step();
  EXPECT_EQ(w.LastStepStats().chunks_awake, 0);
}

TEST(Materials, AcidEatsStoneAndIsUsedUpButNotGlass) {
  World w = Empty(30, 30);
  Walls(w);
  Fill(w, 1, 20, 28, 28, "glass");
  Fill(w, 5, 15, 24, 19, "stone");
  Fill(w, 5, 5, 24, 9, "acid");
  const int64_t stone = Count(w, "stone"), acid = Count(w, "acid");
  w.Step(1500);
  EXPECT_LT(Count(w, "stone"), stone / 2);
  EXPECT_LT(Count(w, "acid"), acid / 2);
  EXPECT_EQ(Count(w, "glass"), 28 * 9);
}

TEST(Materials, SaltDissolvesAndIsRecoveredWhenTheSaltwaterBoils) {
  World w = Empty(30, 30);
  Walls(w);
  Fill(w, 1, 28, 28, 28, "wall");  // the heater goes here later
  Fill(w, 1, 20, 28, 27, "water");
  Fill(w, 10, 10, 19, 12, "salt");
  w.Step(800);
  EXPECT_GT(Count(w, "saltwater"), 20);
  const int64_t dissolved = 30 - Count(w, "salt");
  EXPECT_GT(dissolved, 15);
  // Now boil it dry on a heater.
  Fill(w, 1, 28, 28, 28, "heater");
  ASSERT_EQ(Count(w, "salt") + Count(w, "saltwater"), 30);
  int64_t steam = 0;
  for (int i = 0; i < 80; ++i) {
    w.Step(100);
    steam = std::max(steam, Count(w, "steam"));
  }
  EXPECT_EQ(Count(w, "saltwater"), 0);
  EXPECT_GT(Count(w, "salt"), 25) << "the salt is left behind";
  EXPECT_GT(steam, 0);
}

TEST(Materials, SandSoaksUpTheWaterItSettlesBeside) {
  // A dry heap on the left, a pool poured in on the right against it.
  World w = Empty(60, 40);
  Walls(w);
  Fill(w, 1, 28, 20, 38, "sand");
  Fill(w, 40, 20, 58, 38, "water");
  const int64_t water = Count(w, "water");
  w.Step(600);
  const int64_t wet = Count(w, "wet_sand");
  EXPECT_GT(wet, 5) << "the grains the water reached are wet";
  EXPECT_EQ(Count(w, "sand") + wet, 20 * 11);
  const double used = static_cast<double>(water - Count(w, "water"));
  EXPECT_NEAR(used, wet / 3.0, 3.0 + wet / 6.0) << "a cell of water for three wet grains";
  // Water does not get into the heap: its far side stays dry.
  for (int y = 28; y <= 38; ++y) EXPECT_EQ(w.At(1, y).material, Id("sand")) << "row " << y;
  // Sand hotter than boiling does not soak (the water beside it boils instead).
  World hot = Empty(30, 20);
  Walls(hot);
  Fill(hot, 1, 16, 28, 18, "sand");
  Warm(hot, 1, 16, 28, 18, 400.0f);
  Fill(hot, 1, 15, 28, 15, "water");
  hot.Step(5);
  EXPECT_EQ(Count(hot, "wet_sand"), 0);
}

TEST(Materials, WetSandDriesIntoSandAndSteam) {
  World w = Empty(20, 20);
  Walls(w);
  Fill(w, 5, 17, 14, 18, "wet_sand");
  Warm(w, 5, 17, 14, 18, 130.0f);
  // (In the closed box the steam condenses in the end, and the cooled sand soaks it up again.)
  int steps = 0;
  while (Count(w, "wet_sand") > 0 && steps < 200) w.Step(), ++steps;
  EXPECT_EQ(Count(w, "wet_sand"), 0) << "after " << steps << " steps";
  EXPECT_EQ(Count(w, "sand"), 20);
  EXPECT_GT(Count(w, "steam") + Count(w, "water"), 0);
}

TEST(Materials, GunpowderExplodesAndThrowsWhatLiesOnIt) {
  World w = Empty(60, 60);
  Walls(w);
  Fill(w, 20, 50, 39, 58, "gunpowder");
  Fill(w, 20, 45, 39, 49, "sand");
  const int top = Top(w, "sand");
  w.SetTemperature(30, 55, 300.0f);
  int highest = top;
  for (int i = 0; i < 60; ++i) {
    w.Step();
    highest = std::min(highest, Top(w, "sand"));
  }
  EXPECT_LT(Count(w, "gunpowder"), 20);
  EXPECT_LT(highest, top - 2) << "sand was thrown up";
}

TEST(Materials, BuriedGunpowderThrowsSandUp) {
  // A charge under ten cells of sand: the blast blows its cover out, sand flies up out of the
  // ground, and once it has come down there is a crater over the charge. The flash is too short
  // to melt the sand beside it into glass, and not a grain is lost.
  World w = Empty(200, 150);
  Walls(w);
  Fill(w, 1, 60, 198, 148, "sand");
  Fill(w, 90, 72, 109, 81, "gunpowder");
  const int64_t sand = Count(w, "sand");
  w.SetTemperature(100, 77, 400.0f);
  int most_in_the_air = 0;
  for (int i = 0; i < 60; ++i) {
    w.Step();
    int in_the_air = 0;
    for (int y = 1; y < 59; ++y)
      for (int x = 1; x < 199; ++x) in_the_air += w.At(x, y).material == Id("sand");
    most_in_the_air = std::max(most_in_the_air, in_the_air);
  }
  EXPECT_GT(most_in_the_air, 100) << "sand thrown up";
  w.Step(600);
  EXPECT_EQ(Count(w, "gunpowder"), 0);
  EXPECT_EQ(Count(w, "glass"), 0) << "no glass from the flash";
  EXPECT_EQ(Count(w, "sand"), sand);
  auto surface = [&](int x) {
    int y = 1;
    while (y < 148 && w.At(x, y).material != Id("sand")) ++y;
    return y;
  };
  EXPECT_GE(surface(100), 60 + 4) << "a crater over the charge";
  EXPECT_LE(surface(20), 61) << "the ground away from it as it was";
}

TEST(Materials, MethaneRisesAndBurnsInAFlash) {
  World w = Empty(40, 40);
  Walls(w);
  Fill(w, 10, 30, 29, 37, "methane");
  w.Step(60);
  EXPECT_LT(Top(w, "methane"), 30) << "it rose";
  World cloud = Empty(40, 40);
  Walls(cloud);
  Fill(cloud, 5, 5, 34, 20, "methane");
  cloud.Set(20, 12, Id("fire"));
  cloud.Step(200);
  EXPECT_LT(Count(cloud, "methane"), 30 * 16 / 10);
}

TEST(Materials, PlantsGrowIntoWaterAndBurn) {
  World w = Empty(30, 30);
  Walls(w);
  Fill(w, 1, 15, 28, 28, "water");
  Fill(w, 14, 28, 15, 28, "plant");
  w.Step(3000);
  const int64_t plants = Count(w, "plant");
  EXPECT_GT(plants, 10);
  World dry = Empty(30, 30);
  Walls(dry);
  Fill(dry, 5, 20, 24, 28, "plant");
  Fill(dry, 5, 19, 24, 19, "fire");
  dry.Step(3000);
  EXPECT_LT(Count(dry, "plant"), 20 * 9 * 9 / 10);
  EXPECT_GT(Count(dry, "ash"), 0);
}

TEST(Materials, CoalIsHardToLightAndBurnsLong) {
  World w = Empty(30, 30);
  Walls(w);
  Fill(w, 5, 20, 24, 28, "coal");
  Warm(w, 5, 20, 24, 20, 450.0f);
  w.Step(600);
  EXPECT_GT(Burning(w), 0) << "still burning after 10 s";
  EXPECT_GT(Count(w, "coal"), 100);
}

TEST(Materials, SmokeFromBurningWoodFadesAndLeavesAsh) {
  World w = Empty(30, 30);
  Walls(w);
  Fill(w, 5, 25, 24, 28, "wood");
  Warm(w, 5, 25, 24, 25, 400.0f);
  w.Step(6000);
  EXPECT_GT(Count(w, "ash"), 0);
}

}  // namespace sandfall::test
