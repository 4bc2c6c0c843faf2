// The material compiler's stages on their own: how a moving particle displaces a fluid.
#include <gtest/gtest.h>

#include "tables.h"

namespace sandfall::detail {
namespace {

Props Of(Kind kind, float density) {
  Props p;
  p.kind = kind;
  p.density = density;
  p.fluid =
      kind == Kind::kEmpty || kind == Kind::kLiquid || kind == Kind::kGas || kind == Kind::kFire;
  p.airy = kind == Kind::kEmpty || kind == Kind::kGas || kind == Kind::kFire;
  return p;
}

const Props kAir = Of(Kind::kEmpty, 0.0f);

}  // namespace

TEST(Displacement, AGrainOrADropFallsIntoAirEveryStep) {
  for (Kind kind : {Kind::kPowder, Kind::kLiquid}) {
    const Displacement d = DisplaceChances(Of(kind, 1500.0f), kAir, 0.0f, false);
    EXPECT_EQ(d.sink, 1.0f);
    EXPECT_EQ(d.rise, 0.0f);
  }
}

TEST(Displacement, AGasRisesThroughAirIfLighterAndSinksIfHeavier) {
  const Displacement steam = DisplaceChances(Of(Kind::kGas, 0.6f), kAir, 0.0f, false);
  EXPECT_GT(steam.rise, 0.0f);
  EXPECT_EQ(steam.sink, 0.0f);
  const Displacement heavy = DisplaceChances(Of(Kind::kGas, 3.0f), kAir, 0.0f, false);
  EXPECT_GT(heavy.sink, 0.0f);
  EXPECT_EQ(heavy.rise, 0.0f);
}

TEST(Displacement, HeavierSinksThroughLighterSlowerTheThickerTheLighterIs) {
  const Props water = Of(Kind::kLiquid, 1000.0f), oil = Of(Kind::kLiquid, 800.0f);
  const Displacement thin = DisplaceChances(water, oil, 0.0f, false);
  const Displacement thick = DisplaceChances(water, oil, 0.8f, false);
  EXPECT_GT(thin.sink, thick.sink);
  EXPECT_GT(thick.sink, 0.0f);
  EXPECT_EQ(thin.rise, 0.0f);
  EXPECT_GT(DisplaceChances(oil, water, 0.0f, false).rise, 0.0f) << "oil rises through water";
}

TEST(Displacement, AGrainNeverRisesAndAFlameNeverRisesThroughALiquid) {
  const Props water = Of(Kind::kLiquid, 1000.0f);
  const Displacement grain = DisplaceChances(Of(Kind::kPowder, 500.0f), water, 0.0f, false);
  EXPECT_EQ(grain.rise, 0.0f);
  const Displacement flame = DisplaceChances(Of(Kind::kFire, 0.3f), water, 0.0f, false);
  EXPECT_EQ(flame.rise, 0.0f);
  EXPECT_EQ(flame.sink, 0.0f);
  EXPECT_GT(DisplaceChances(Of(Kind::kFire, 0.3f), kAir, 0.0f, false).rise, 0.0f);
}

TEST(Displacement, WhatQuenchesAFlameMeetsItRatherThanFallingThroughIt) {
  const Props water = Of(Kind::kLiquid, 1000.0f), flame = Of(Kind::kFire, 0.3f);
  const Displacement quencher = DisplaceChances(water, flame, 0.0f, true);
  EXPECT_EQ(quencher.sink, 0.0f);
  EXPECT_EQ(quencher.rise, 0.0f);
  EXPECT_GT(DisplaceChances(water, flame, 0.0f, false).sink, 0.0f)
      << "what does not quench it falls through";
}

}  // namespace sandfall::detail
