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
  // A row of flames laid over a pool of oil and over a block of wood, wall to wall: how long
  // until half the top row has caught (or burnt away)?
  auto steps_to_catch = [](const std::string& fuel) {
    World w = Empty(60, 40);
    Walls(w);
    Fill(w, 1, 20, 58, 38, fuel);
    Fill(w, 1, 19, 58, 19, "fire");
    for (int s = 1; s <= 3000; ++s) {
      w.Step();
      int caught = 0;
      for (int x = 1; x < 59; ++x) {
        const Cell& c = w.At(x, 20);
        caught += c.Burning() || c.material != Id(fuel) ? 1 : 0;
      }
      if (caught >= 29) return s;
    }
    return 3000;
  };
  const int oil = steps_to_catch("oil"), wood = steps_to_catch("wood");
  EXPECT_LT(oil, 30) << "oil catches within half a second";
  EXPECT_GT(wood, 5 * oil) << "oil " << oil << " steps, wood " << wood;
  EXPECT_LT(wood, 3000) << "wood catches too, in the end";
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
  // A flame is hot air and holds little heat: a bed of flames boils a few cells of the water
  // that puts it out, no more.
  EXPECT_GT(steam_doused, 0);
  EXPECT_LT(steam_doused, 50);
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
  // It rises into a cloud under the ceiling, which cools only through the air round it: it rains
  // back over a couple of minutes.
  w.Step(9000);
  EXPECT_EQ(Count(w, "steam"), 0);
  EXPECT_EQ(Count(w, "water"), 40 * 11);
}

namespace {

/// Cells of `material` hot enough to glow (480 C, where everything starts to glow dull red).
int64_t Glowing(const World& w, const std::string& material) {
  int64_t n = 0;
  for (int y = 0; y < w.Height(); ++y)
    for (int x = 0; x < w.Width(); ++x)
      n += w.At(x, y).material == Id(material) && w.Temperature(x, y) >= 480.0f ? 1 : 0;
  return n;
}

}  // namespace

TEST(Fire, WoodBurnsAtAWatchableRate) {
  // A plank on two stone posts, lit at one end: the fire takes hold and works along it, with
  // embers, flames and smoke, for a player to watch, and the plank is gone within a minute.
  World w = Empty(200, 80);
  Walls(w);
  Fill(w, 60, 50, 139, 57, "wood");
  Fill(w, 60, 58, 61, 78, "wall");
  Fill(w, 138, 58, 139, 78, "wall");
  Fill(w, 62, 58, 62, 60, "fire");
  const int64_t plank = Count(w, "wood");
  int64_t most_burning = 0, most_flames = 0, most_smoke = 0;
  for (int s = 1; s <= 3600; ++s) {
    w.Step();
    most_burning = std::max(most_burning, Burning(w));
    if (s % 30 == 0) {
      most_flames = std::max(most_flames, Count(w, "fire"));
      most_smoke = std::max(most_smoke, Count(w, "smoke"));
    }
    if (s == 300) {
      EXPECT_GT(Count(w, "wood"), plank / 2) << "not gone in a flash";
    }
  }
  EXPECT_LT(Count(w, "wood"), plank / 10) << "mostly gone within a minute";
  EXPECT_GT(most_burning, 40) << "embers";
  EXPECT_GT(most_flames, 100) << "flames";
  EXPECT_GT(most_smoke, 300) << "smoke";
}

TEST(Fire, ABlockOfWoodLitOnTopBurnsDownIntoIt) {
  // Burnt-out wood leaves a little ash (most of it goes up as gas), so the fire is not buried
  // under its own ash: it eats down into a big block, not only its edges.
  World w = Empty(220, 120);
  Walls(w);
  Fill(w, 40, 60, 179, 109, "wood");
  Fill(w, 40, 110, 179, 118, "wall");
  Fill(w, 40, 58, 179, 59, "fire");
  const int64_t block = Count(w, "wood");
  w.Step(2400);  // 40 s
  // Only what has air beside it burns, so the block burns from its top down, a row in a few
  // seconds.
  EXPECT_LT(Count(w, "wood"), block * 4 / 5);
  int lowest_top = 0;  // the top of the wood in the middle of the block has come down
  for (int y = 0; y < 120; ++y)
    if (w.At(110, y).material == Id("wood")) {
      lowest_top = y;
      break;
    }
  EXPECT_GT(lowest_top, 65);
}

TEST(Fire, AshCoolsWithinSeconds) {
  // What a fire leaves glows while it is hot, but stops glowing within seconds once the fire
  // beside it is out.
  World w = Empty(120, 60);
  Walls(w);
  Fill(w, 30, 40, 89, 47, "wood");
  Fill(w, 30, 48, 89, 58, "wall");
  Fill(w, 30, 38, 89, 39, "fire");
  int s = 0;
  for (; s < 6000 && (Count(w, "fire") > 0 || Burning(w) > 0); s += 10) w.Step(10);
  ASSERT_LT(s, 6000) << "the fire went out";
  EXPECT_GT(Count(w, "ash"), 0);
  w.Step(300);  // 5 s
  EXPECT_EQ(Glowing(w, "ash"), 0);
}

TEST(Fire, FlamesLickUpward) {
  // Flames rise from what burns as tongues, mostly straight up: the flames over a burning strip
  // stay over it rather than drifting off sideways as a cloud.
  World w = Empty(200, 120);
  Walls(w);
  Fill(w, 90, 100, 109, 118, "wood");
  Fill(w, 90, 99, 109, 99, "fire");
  w.Step(300);
  int64_t over = 0, beside = 0, high = 0;
  for (int y = 1; y < 99; ++y)
    for (int x = 1; x < 199; ++x) {
      if (w.At(x, y).material != Id("fire")) continue;
      (x >= 85 && x <= 114 ? over : beside) += 1;
      high += y < 80 ? 1 : 0;
    }
  EXPECT_GT(over, 40);
  EXPECT_GT(over, 4 * beside);
  EXPECT_GT(high, 10) << "they reach up";
}

}  // namespace sandfall::test
