// The catalogue's experiments where fire, water, heat and steam meet (tools/experiments.h), each
// judged as a player would see it, at its usual size and at another size, depth or seed.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "experiments.h"
#include "grid.h"

namespace sandfall::test {
namespace {

using experiments::Lab;
using Variant = experiments::Setup;  // (gtest's Test has a Setup of its own)

/// Flames and burning particles: what a player sees as fire.
int64_t Fire(const World& w) {
  return Burning(w) + Count(w, "fire");
}

/// The lowest row (largest y) that holds a burning particle, or -1.
int LowestBurning(const World& w) {
  for (int y = w.Height() - 1; y >= 0; --y)
    for (int x = 0; x < w.Width(); ++x)
      if (w.At(x, y).Burning()) return y;
  return -1;
}

/// The hottest cell of `material`, degrees C (-273 if there is none).
float Hottest(const World& w, const std::string& material) {
  float t = kMinTemperature;
  for (int y = 0; y < w.Height(); ++y)
    for (int x = 0; x < w.Width(); ++x)
      if (w.At(x, y).material == Id(material)) t = std::max(t, w.Temperature(x, y));
  return t;
}

/// Steps the lab to `seconds`, calling `each` after every second of game time.
void Watch(Lab& lab, int seconds, const std::function<void(int)>& each) {
  for (int s = 1; s <= seconds; ++s) {
    lab.Seconds(s);
    each(s);
  }
}

std::string Name(const Variant& s) {
  return std::to_string(s.width) + "x" + std::to_string(s.height) + ", depth " +
         std::to_string(s.depth) + ", seed " + std::to_string(s.seed);
}

// [SECTION] Burning oil on a pond

class OilFireOnPond : public ::testing::TestWithParam<Variant> {};

TEST_P(OilFireOnPond, TheOilBurnsAwayOnTheSurfaceAndThePondStaysWater) {
  Lab lab("oil_fire_on_pond", GetParam());
  const Variant& s = lab.setup();
  const int surface = s.height - 4 - s.depth;  // the pond's top row of water
  const int64_t water = Count(lab.world, "water"), oil = Count(lab.world, "oil");
  int64_t least_water = water, most_fire = 0;
  int deepest = -1;
  Watch(lab, 60, [&](int) {
    least_water = std::min(least_water, Count(lab.world, "water"));
    most_fire = std::max(most_fire, Fire(lab.world));
    deepest = std::max(deepest, LowestBurning(lab.world));
  });
  EXPECT_GT(most_fire, 100) << Name(s) << ": it burned";
  EXPECT_LE(Count(lab.world, "oil"), oil / 10) << Name(s) << ": the oil burned away";
  EXPECT_EQ(Fire(lab.world), 0) << Name(s) << ": and then the fire was out";
  // The last of the film burns on the water itself and boils a cell of it for about each cell
  // of oil: at the worst, with that steam still in the air, four fifths of the pond is water.
  EXPECT_GE(least_water, water * 8 / 10) << Name(s) << ": the water under it stayed water";
  EXPECT_EQ(Count(lab.world, "water") + Count(lab.world, "steam"), water) << "none was lost";
  // Burning oil floats: nothing burns more than a few rows under the pond's surface (the dip
  // its boiling makes before the pond flows into it).
  EXPECT_LE(deepest, surface + 6) << Name(s);
}

TEST_P(OilFireOnPond, TheHeatItGivesIsNeverMoreThanTheOilHeld) {
  // Each cell of oil holds 2400 of heat (heat capacity x degrees C); to boil a cell of water
  // from 22 C takes 4 x (125 - 22) = 412. So the oil burnt so far can never have boiled more
  // than 2400 / 412 cells of water a cell, nor added more heat to the world than 2400 a cell.
  Lab lab("oil_fire_on_pond", GetParam());
  const double held = lab.world.Materials().Def(Id("oil")).burn_heat;
  const int64_t water = Count(lab.world, "water"), oil = Count(lab.world, "oil");
  const double heat = lab.world.TotalHeat();
  Watch(lab, 30, [&](int second) {
    const double burnt = static_cast<double>(oil - Count(lab.world, "oil") + Burning(lab.world));
    const double boiled = static_cast<double>(water - Count(lab.world, "water"));
    EXPECT_LE(boiled, burnt * held / 412.0 + 1) << Name(lab.setup()) << " at " << second << " s";
    // The burn of each cell is random; over hundreds of them their heat is within a few % of
    // what they held on average.
    EXPECT_LE(lab.world.TotalHeat() - heat, 1.1 * burnt * held + 1000)
        << Name(lab.setup()) << " at " << second << " s";
  });
}

INSTANTIATE_TEST_SUITE_P(Experiments, OilFireOnPond,
                         ::testing::Values(Variant{}, Variant{300, 160, 15, 3},
                                           Variant{300, 160, 40, 2}),
                         [](const ::testing::TestParamInfo<Variant>& info) {
                           return info.param.width == 0
                                      ? std::string("Usual")
                                      : "Width" + std::to_string(info.param.width) + "Depth" +
                                            std::to_string(info.param.depth);
                         });

// [SECTION] A flood over burning oil

class FloodOnBurningOil : public ::testing::TestWithParam<Variant> {};

TEST_P(FloodOnBurningOil, PutsTheFireOutWithinSecondsAndTheLakeStays) {
  Lab lab("flood_on_burning_oil", GetParam());
  lab.Seconds(4);  // the flood is tipped at 4 s, over oil burning from wall to wall
  ASSERT_GT(Fire(lab.world), 100) << Name(lab.setup());
  const int64_t flood = Count(lab.world, "water");
  lab.Seconds(10);
  EXPECT_EQ(Fire(lab.world), 0) << Name(lab.setup()) << ": out within seconds of landing";
  Watch(lab, 60, [&](int second) {
    if (second > 10) {
      EXPECT_EQ(Fire(lab.world), 0) << "and it stays out, " << second << " s";
    }
  });
  EXPECT_GE(Count(lab.world, "water"), flood * 99 / 100) << "the lake stays a lake";
  EXPECT_GT(Count(lab.world, "oil"), 0) << "the oil that did not burn floats on it";
}

INSTANTIATE_TEST_SUITE_P(Experiments, FloodOnBurningOil,
                         ::testing::Values(Variant{}, Variant{300, 160, 25, 4}));

// [SECTION] Water on a campfire, rain on a fire

TEST(CampfireDoused, TheWaterFallsThroughTheFlamesAndPutsThemOutFromTheTop) {
  for (const Variant& setup : {Variant{}, Variant{240, 140, 0, 5}}) {
    Lab lab("campfire_doused", setup);
    const int ground = lab.setup().height - 4, cx = lab.setup().width / 2;
    lab.Seconds(5);  // the jug is tipped over the fire at 5 s
    ASSERT_GT(Fire(lab.world), 50) << Name(lab.setup());
    const int64_t wood = Count(lab.world, "wood");
    // Within a second and a half it reaches the logs through the flames over them.
    bool reached = false;
    int64_t steam = 0;
    for (int step = 300; step < 390 && !reached; ++step) {
      lab.To(static_cast<uint64_t>(step));
      for (int x = cx - 14; x <= cx + 14; ++x)
        reached = reached || lab.world.At(x, ground - 7).material == Id("water");
    }
    EXPECT_TRUE(reached) << Name(lab.setup()) << ": the water did not get through the flames";
    Watch(lab, 9, [&](int) { steam = std::max(steam, Count(lab.world, "steam")); });
    EXPECT_EQ(Fire(lab.world), 0) << Name(lab.setup()) << ": out within 4 s of the pouring";
    EXPECT_GT(steam, 0) << "the embers hiss";
    lab.Seconds(60);
    EXPECT_EQ(Fire(lab.world), 0) << "and it stays out";
    EXPECT_GT(Count(lab.world, "wood"), wood * 8 / 10) << "what was left of the logs is kept";
  }
}

TEST(RainOnFire, TenSecondsOfRainPutAWoodFireOutForGood) {
  for (const Variant& setup : {Variant{}, Variant{300, 160, 0, 6}}) {
    Lab lab("rain_on_fire", setup);
    lab.Seconds(5);
    ASSERT_GT(Fire(lab.world), 50) << Name(lab.setup()) << ": it burns well when the rain comes";
    lab.Seconds(15);  // the rain ends
    EXPECT_EQ(Fire(lab.world), 0) << Name(lab.setup()) << ": out when the rain ends";
    lab.Seconds(18);
    EXPECT_EQ(Fire(lab.world), 0) << Name(lab.setup()) << ": and not back 3 s later";
    EXPECT_LT(Hottest(lab.world, "wood"), 300.0f) << "the soaked wood is below its ignition point";
    lab.Seconds(60);
    EXPECT_EQ(Fire(lab.world), 0) << Name(lab.setup()) << ": nor a minute on";
  }
}

TEST(RainOnFire, RainSlowsTheBurningMarkedly) {
  // The same fire with no rain burns its wood away; under the rain most of it is left.
  Lab rained("rain_on_fire");
  rained.Seconds(60);
  World dry = Empty(200, 140);
  Fill(dry, 0, 136, 199, 139, "wall");
  Fill(dry, 85, 126, 115, 135, "wood");
  Fill(dry, 85, 124, 115, 125, "fire");
  const int64_t wood = Count(dry, "wood");
  dry.Step(3600);
  EXPECT_LT(Count(dry, "wood"), wood / 2) << "with no rain it burns away";
  EXPECT_GT(Count(rained.world, "wood"), wood * 3 / 4) << "the rain saved most of it";
}

// [SECTION] Boiling

TEST(PotOnHeater, BoilsDownWithinTwoMinutesAndItsSteamRisesAway) {
  for (const Variant& setup : {Variant{}, Variant{300, 300, 20, 7}}) {
    Lab lab("pot_on_heater", setup);
    const Variant& s = lab.setup();
    const int cx = s.width / 2, half = std::min(30, s.width / 2 - 10);
    const int rim = s.height - 4 - 3 - s.depth - 10;
    auto in_pot = [&] {
      int64_t n = 0;
      for (int y = rim; y < s.height; ++y)
        for (int x = cx - half; x <= cx + half; ++x)
          n += lab.world.At(x, y).material == Id("water");
      return n;
    };
    const int64_t water = in_pot();
    int64_t high = 0, steam_seen = 0;
    Watch(lab, 120, [&](int second) {
      // Nothing is lost: every cell of the water is water or steam.
      ASSERT_EQ(Count(lab.world, "water") + Count(lab.world, "steam"), water)
          << Name(s) << " at " << second << " s";
      if (second == 30) {
        // The steam has risen away from the pot: most of it is more than 40 rows over its rim,
        // not condensing and raining straight back.
        for (int y = 0; y < rim - 40; ++y)
          for (int x = 0; x < s.width; ++x) high += lab.world.At(x, y).material == Id("steam");
        steam_seen = Count(lab.world, "steam");
      }
    });
    EXPECT_GT(steam_seen, 0) << Name(s);
    EXPECT_GT(high, steam_seen / 2) << Name(s) << ": " << high << " of " << steam_seen;
    EXPECT_LE(in_pot(), water * 6 / 10) << Name(s) << ": the pot boiled down";
  }
}

TEST(SaltwaterBoils, IntoSteamAndItsSaltAndNothingIsLost) {
  for (const Variant& setup : {Variant{}, Variant{200, 160, 30, 8}}) {
    Lab lab("saltwater_boils", setup);
    const int64_t brine = Count(lab.world, "saltwater");
    int64_t most_steam = 0;
    Watch(lab, 60, [&](int second) {
      // A cell of salt water is a cell of salt and a cell of water: it boils into both, and the
      // water that rains back dissolves some of the salt again.
      const int64_t salt = Count(lab.world, "salt"), left = Count(lab.world, "saltwater");
      ASSERT_EQ(salt + left, brine) << Name(lab.setup()) << " at " << second << " s";
      ASSERT_EQ(Count(lab.world, "water") + Count(lab.world, "steam") + left, brine)
          << Name(lab.setup()) << " at " << second << " s";
      most_steam = std::max(most_steam, Count(lab.world, "steam"));
    });
    EXPECT_GT(most_steam, 0) << Name(lab.setup());
    EXPECT_GT(Count(lab.world, "salt"), brine / 10) << Name(lab.setup()) << ": salt is left";
  }
}

// [SECTION] Ice, lava, snow

TEST(IceInWater, ACubeMeltsWithinAMinuteAndChillsTheWaterRoundIt) {
  for (const Variant& setup : {Variant{}, Variant{240, 160, 60, 9}}) {
    Lab lab("ice_in_water", setup);
    const int64_t ice = Count(lab.world, "ice");
    float coldest = 22.0f;
    lab.Seconds(5);
    EXPECT_GT(Count(lab.world, "ice"), ice / 2) << Name(lab.setup()) << ": not gone at once";
    EXPECT_LT(Count(lab.world, "ice"), ice) << Name(lab.setup()) << ": but melting";
    for (int y = 0; y < lab.world.Height(); ++y)
      for (int x = 0; x < lab.world.Width(); ++x)
        if (lab.world.At(x, y).material == Id("water"))
          coldest = std::min(coldest, lab.world.Temperature(x, y));
    EXPECT_LT(coldest, 5.0f) << Name(lab.setup()) << ": the water by it is chilled";
    lab.Seconds(60);
    EXPECT_EQ(Count(lab.world, "ice"), 0) << Name(lab.setup()) << ": melted within a minute";
  }
}

TEST(LavaIntoPool, HissesIntoSteamAndSetsIntoStoneOnTheBottom) {
  Lab lab("lava_into_pool");
  const int64_t water = Count(lab.world, "water");
  int64_t steam = 0;
  Watch(lab, 60, [&](int) { steam = std::max(steam, Count(lab.world, "steam")); });
  EXPECT_GT(steam, 100);
  EXPECT_EQ(Count(lab.world, "lava"), 0);
  EXPECT_GT(Count(lab.world, "stone"), 500);
  // The stone lies on the bottom of the pool, under the water.
  const int floor = lab.setup().height - 5;
  EXPECT_EQ(lab.world.At(lab.setup().width / 2, floor).material, Id("stone"));
  EXPECT_GE(Count(lab.world, "water") + Count(lab.world, "steam"), water - 1);
}

TEST(SnowOnHeater, MeltsIntoWaterThatBoilsAwayAndNothingIsLost) {
  Lab lab("snow_on_heater");
  const int64_t snow = Count(lab.world, "snow");
  lab.Seconds(60);
  EXPECT_EQ(Count(lab.world, "snow"), 0);
  EXPECT_GT(Count(lab.world, "steam"), 0);
  EXPECT_EQ(Count(lab.world, "water") + Count(lab.world, "steam") + Count(lab.world, "ice"), snow);
}

// [SECTION] A deep charge

/// The most grains of sand seen above a deep charge's old surface (at least two rows over it)
/// in its first 10 s, and the highest of them, rows over the surface.
struct Thrown {
  int64_t most = 0;
  int highest = 0;
};
Thrown ThrownBy(Lab& lab) {
  const int surface = lab.setup().height - 4 - lab.setup().depth - 24;
  Thrown t;
  for (int step = 1; step <= 600; ++step) {
    lab.To(static_cast<uint64_t>(step));
    int64_t n = 0;
    for (int y = 0; y < surface - 2; ++y)
      for (int x = 0; x < lab.world.Width(); ++x)
        if (lab.world.At(x, y).material == Id("sand")) {
          ++n;
          t.highest = std::max(t.highest, surface - y);
        }
    t.most = std::max(t.most, n);
  }
  return t;
}

TEST(DeepCharge, HeavesItsCoverAndThrowsSandWellAboveTheSurface) {
  for (const Variant& setup : {Variant{}, Variant{400, 200, 30, 4}}) {
    Lab lab("deep_charge", setup);
    const Thrown t = ThrownBy(lab);
    EXPECT_GT(t.most, 150) << Name(lab.setup()) << ": grains thrown out";
    EXPECT_GT(t.highest, 20) << Name(lab.setup()) << ": rows high";
  }
}

TEST(DeepCharge, ThrowsLessTheDeeperItLies) {
  Lab shallow("deep_charge", Variant{0, 0, 20, 1}), deep("deep_charge", Variant{0, 0, 50, 1});
  const Thrown near = ThrownBy(shallow), far = ThrownBy(deep);
  EXPECT_GT(near.most, far.most) << near.most << " grains under 20 rows, " << far.most
                                 << " under 50";
}

// [SECTION] Cement

/// The pile of cement and concrete between columns x0 and x1 (inclusive): its height above the
/// floor (rows, the floor's row being `floor`) and how many columns it covers.
struct Pile {
  int height = 0, covered = 0;
};
Pile PileOf(const World& w, int x0, int x1, int floor) {
  Pile pile;
  for (int x = x0; x <= x1; ++x) {
    int top = floor + 1;
    for (int y = floor; y >= 0; --y) {
      const uint8_t m = w.At(x, y).material;
      if (m == Id("cement") || m == Id("concrete")) top = y;
    }
    pile.height = std::max(pile.height, floor + 1 - top);
    pile.covered += top <= floor ? 1 : 0;
  }
  return pile;
}

TEST(CementIntoWater, SinksAndSpreadsOverTheBottomAsOnADryFloor) {
  for (const Variant& setup : {Variant{}, Variant{320, 160, 30, 6}}) {
    Lab lab("cement_into_water", setup);
    lab.Seconds(60);
    const int w = lab.setup().width, floor = lab.setup().height - 5, half = w / 2;
    const Pile dry = PileOf(lab.world, 4, half - 5, floor),
               wet = PileOf(lab.world, half + 4, w - 5, floor);
    EXPECT_GT(dry.covered, 0) << Name(lab.setup());
    EXPECT_LE(wet.height, dry.height * 3 / 2 + 2)
        << Name(lab.setup()) << ": a low mound, not a spire (" << wet.height << " rows high, "
        << dry.height << " on the dry floor)";
    EXPECT_GE(wet.covered, dry.covered * 4 / 5)
        << Name(lab.setup()) << ": " << wet.covered << " columns covered, " << dry.covered
        << " on the dry floor";
    // It has set under the water, and none of it floats.
    EXPECT_GT(Count(lab.world, "concrete"), 0) << Name(lab.setup());
  }
}

}  // namespace
}  // namespace sandfall::test
