// What the sound hears: only what is in view, fire as burning, water on lava as a sizzle,
// falling water, and a blast when gunpowder goes off (not when the player erases it).
#include "listen.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "grid.h"

namespace sandfall::app {
namespace {

TEST(Listener, HearsFireInViewOnly) {
  World w = test::Empty(200, 100);
  test::Fill(w, 10, 80, 40, 99, "wood");
  w.Step();
  test::Fill(w, 10, 75, 40, 79, "fire");
  Listener l;
  const audio::Scene near = l.Listen(w, 0, 0, 99, 99, 0);
  EXPECT_GE(near.burning, 150);
  const audio::Scene far = l.Listen(w, 100, 0, 199, 99, 0);
  EXPECT_EQ(far.burning, 0) << "a fire off screen is not heard";
}

TEST(Listener, HearsWaterMeetingLavaAsASizzle) {
  World w = test::Empty(100, 60);
  test::Fill(w, 0, 50, 99, 59, "lava");
  Listener l;
  EXPECT_EQ(l.Listen(w, 0, 0, 99, 59, 0).sizzling, 0) << "lava alone does not sizzle";
  test::Fill(w, 0, 45, 99, 49, "water");
  EXPECT_GE(l.Listen(w, 0, 0, 99, 59, 1).sizzling, 100);
}

TEST(Listener, HearsPouredWaterFlowAndStillWaterNot) {
  World w = test::Empty(100, 100);
  test::Fill(w, 30, 0, 60, 10, "water");
  Listener l;
  double flowing = 0, splashing = 0;
  for (int i = 0; i < 40; ++i) {
    w.Step();
    const audio::Scene s = l.Listen(w, 0, 0, 99, 99, 0);
    flowing = std::max(flowing, s.flowing), splashing = std::max(splashing, s.splashing);
  }
  EXPECT_GT(flowing, 100);
  EXPECT_GT(splashing, 10) << "falling fast onto the floor";
  w.Step(900);
  EXPECT_LT(l.Listen(w, 0, 0, 99, 99, 0).flowing, 20) << "a settled pool is quiet";
}

TEST(Listener, AnExplosionIsABlastButErasingGunpowderIsNot) {
  World w = test::Empty(100, 100);
  test::Fill(w, 0, 90, 99, 99, "wall");
  test::Fill(w, 30, 70, 70, 89, "gunpowder");
  Listener l;
  l.Listen(w, 0, 0, 99, 99, 0);
  w.Step();
  l.Listen(w, 0, 0, 99, 99, 0);
  EXPECT_EQ(l.blast(), 0) << "resting gunpowder";
  test::Fill(w, 30, 70, 40, 89, "empty");
  l.Listen(w, 0, 0, 99, 99, 1);  // the player's edit: the count changed, no blast
  EXPECT_EQ(l.blast(), 0);
  test::Fill(w, 50, 69, 52, 69, "fire");
  double heard = 0;
  for (int i = 0; i < 60; ++i) {
    w.Step();
    l.Listen(w, 0, 0, 99, 99, 1);
    heard += l.blast();
  }
  EXPECT_GT(heard, 200) << "the pile went off";
}

TEST(Listener, ABlastSetOffByThePlayerIsHeardEvenIfItIsOverBeforeTheNextLook) {
  World w = test::Empty(100, 100);
  test::Fill(w, 0, 90, 99, 99, "wall");
  test::Fill(w, 30, 70, 70, 89, "gunpowder");
  Listener l;
  l.Listen(w, 0, 0, 99, 99, 0);
  test::Fill(w, 50, 69, 52, 69, "fire");  // the player's edit ...
  l.Rebase(w, 0, 0, 99, 99, 1);           // ... taken in before the world steps on
  w.Step(60);                             // a slow frame: the pile goes off in it
  l.Listen(w, 0, 0, 99, 99, 1);
  EXPECT_GT(l.blast(), 200);
}

TEST(Listener, ALargeViewIsSampledWithinItsBudget) {
  World w = test::Empty(1000, 1000);
  test::Fill(w, 0, 500, 999, 999, "fire");
  Listener l;
  const audio::Scene s = l.Listen(w, 0, 0, 999, 999, 0, 10000);
  EXPECT_NEAR(s.burning, 500000, 50000) << "counted every n-th cell, n times";
}

}  // namespace
}  // namespace sandfall::app
