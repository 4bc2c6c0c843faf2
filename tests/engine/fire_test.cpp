// Fire: ignition, burning out into smoke, dying out, and water putting it out.
#include <gtest/gtest.h>

#include "grid.h"

namespace sandfall::test {

TEST(Fire, FireLeftAloneDiesOut) {
  World w = Empty(60, 60);
  Walls(w);
  Fill(w, 20, 40, 40, 50, "fire");
  w.Step(60);
  EXPECT_LT(Count(w, "fire"), 21 * 11 / 4);
  w.Step(600);
  EXPECT_EQ(Count(w, "fire"), 0);
}

TEST(Fire, BurnsOilAwayIntoSmokeAndDiesOut) {
  World w = Empty(100, 80);
  Walls(w);
  Fill(w, 1, 60, 98, 78, "oil");
  Fill(w, 50, 58, 52, 59, "fire");
  bool saw_smoke = false;
  for (int i = 0; i < 6000 && (Count(w, "oil") > 0 || Count(w, "fire") > 0); ++i) {
    w.Step();
    if (i % 50 == 0) saw_smoke = saw_smoke || Count(w, "smoke") > 100;
  }
  EXPECT_EQ(Count(w, "oil"), 0);
  EXPECT_EQ(Count(w, "fire"), 0);
  EXPECT_TRUE(saw_smoke);
  w.Step(1500);
  EXPECT_EQ(Count(w, "smoke"), 0) << "smoke fades away";
}

TEST(Fire, IgnitesOilQuicklyAndWoodSlowly) {
  auto burnt_after = [](const std::string& fuel, int steps) {
    World w = Empty(60, 40);
    Walls(w);
    Fill(w, 10, 20, 49, 38, fuel);
    Fill(w, 10, 19, 49, 19, "fire");
    w.Step(steps);
    int64_t burning = 0;
    CellView cells = w.Cells();
    for (int y = 0; y < 40; ++y)
      for (int x = 0; x < 60; ++x) burning += cells.At(x, y).Burning() ? 1 : 0;
    return burning + (40 * 19 - Count(w, fuel));
  };
  // Oil is caught (burning or burnt) far faster than wood.
  EXPECT_GT(burnt_after("oil", 30), 5 * burnt_after("wood", 30));
  EXPECT_GT(burnt_after("wood", 30), 0);
}

TEST(Fire, WoodBurnsOutIntoSmoke) {
  World w = Empty(40, 60);
  Walls(w);
  Fill(w, 15, 30, 24, 39, "wood");
  Fill(w, 15, 40, 24, 41, "fire");
  int64_t max_smoke = 0;
  for (int i = 0; i < 5000; ++i) {
    w.Step();
    max_smoke = std::max(max_smoke, Count(w, "smoke"));
  }
  EXPECT_EQ(Count(w, "wood"), 0);
  EXPECT_GT(max_smoke, 10);
}

TEST(Fire, WaterPutsFireOutAsSteam) {
  auto fire_after = [](bool water, int64_t* steam) {
    World w = Empty(60, 40);
    Walls(w);
    Fill(w, 10, 34, 49, 38, "fire");
    if (water) Fill(w, 10, 20, 49, 33, "water");
    *steam = 0;
    for (int i = 0; i < 20; ++i) {
      w.Step();
      *steam = std::max(*steam, Count(w, "steam"));
    }
    return Count(w, "fire");
  };
  int64_t steam_alone = 0, steam_doused = 0;
  const int64_t alone = fire_after(false, &steam_alone);
  const int64_t doused = fire_after(true, &steam_doused);
  EXPECT_GT(alone, 50);
  EXPECT_LT(doused, alone / 4) << "alone " << alone << ", doused " << doused;
  EXPECT_EQ(steam_alone, 0);
  EXPECT_GT(steam_doused, 100);
}

TEST(Fire, WaterPutsOutBurningWoodAndTheWoodStays) {
  World w = Empty(40, 40);
  Walls(w);
  Fill(w, 10, 30, 29, 38, "wood");
  Fill(w, 10, 29, 29, 29, "fire");
  w.Step(40);  // the top of the wood catches
  Fill(w, 10, 5, 29, 25, "water");
  w.Step(300);
  int64_t burning = 0;
  CellView cells = w.Cells();
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) burning += cells.At(x, y).Burning() ? 1 : 0;
  EXPECT_EQ(burning, 0);
  EXPECT_GT(Count(w, "wood"), 20 * 9 * 3 / 4);
  EXPECT_EQ(Count(w, "fire"), 0);
}

TEST(Fire, SteamCondensesBackIntoWater) {
  World w = Empty(60, 60);
  Walls(w);
  Fill(w, 10, 40, 49, 50, "steam");
  w.Step(3000);
  EXPECT_EQ(Count(w, "steam"), 0);
  EXPECT_EQ(Count(w, "water"), 40 * 11);
}

}  // namespace sandfall::test
