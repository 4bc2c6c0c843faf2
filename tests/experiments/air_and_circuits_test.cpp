// The catalogue's experiments with wind and circuits (tools/experiments.h): fans that blow the way
// they were painted, and a switch turned on and off, at their usual size and at others.
#include <gtest/gtest.h>

#include <string>

#include "experiments.h"
#include "grid.h"

namespace sandfall::test {
namespace {

using experiments::Lab;
using Variant = experiments::Setup;  // (gtest's Test has a Setup of its own)

/// The middle of the smoke in columns x0..x1, cells; false if there is none.
bool SmokeMiddle(const World& w, int x0, int x1, double& mx, double& my) {
  const int smoke = Id("smoke");
  double sx = 0, sy = 0, n = 0;
  for (int y = 0; y < w.Height(); ++y)
    for (int x = x0; x <= x1; ++x)
      if (w.At(x, y).material == smoke) sx += x, sy += y, ++n;
  if (n < 20) return false;
  mx = sx / n, my = sy / n;
  return true;
}

/// Whether any lamp cell holds charge in some step of the next 16 (a battery's current gives
/// one a pulse every 8 steps).
bool LampLitOver16Steps(Lab& lab) {
  const int lamp = Id("lamp");
  const uint64_t from = lab.world.StepCount();
  for (uint64_t s = from + 1; s <= from + 16; ++s) {
    lab.To(s);
    for (int y = 0; y < lab.world.Height(); ++y)
      for (int x = 0; x < lab.world.Width(); ++x)
        if (lab.world.At(x, y).material == lamp && lab.world.ChargeAt(x, y) != Charge::kNone)
          return true;
  }
  return false;
}

}  // namespace

TEST(Experiments, EachFanBlowsTheSmokeInFrontOfItTheWayItWasPainted) {
  for (const Variant& v : {Variant{}, Variant{400, 160, 40, 3}, Variant{0, 0, 20, 7}}) {
    Lab lab("fans_blow_smoke", v);
    const Variant& s = lab.setup();
    lab.Seconds(4);
    const int room = s.width / 4;
    double mx[4], my[4];
    for (int r = 0; r < 4; ++r)
      ASSERT_TRUE(SmokeMiddle(lab.world, r * room, r * room + room - 1, mx[r], my[r]))
          << "room " << r << " has smoke, " << s.width << "x" << s.height;
    // How far the middle of each room's smoke has gone from where it was poured (21 cells in
    // front of the fan), the way the fan was painted to blow.
    const double right = mx[0] - 21, left = (room - 1 - 21) - (mx[1] - room);
    const double up = (s.height - 1 - 21) - my[2], down = my[3] - 21;
    const std::string at = std::to_string(s.width) + "x" + std::to_string(s.height);
    EXPECT_GT(right, room * 0.1) << "the fan on the left blows right, " << at;
    EXPECT_GT(left, room * 0.1) << "the fan on the right blows left, " << at;
    EXPECT_GT(down, 0) << "the fan under the ceiling holds the smoke down against its rise, " << at;
    EXPECT_GT(up, down + 25) << "the fan on the floor blows it up, " << at;
  }
}

TEST(Experiments, ASwitchIsTurnedOnByPscnAndOffByNscnTwice) {
  for (const Variant& v : {Variant{}, Variant{240, 40, 0, 5}}) {
    Lab lab("switch_on_and_off", v);
    lab.To(100);
    EXPECT_FALSE(LampLitOver16Steps(lab)) << "off: the battery's current stops at the switch";
    lab.To(160);
    EXPECT_TRUE(LampLitOver16Steps(lab)) << "on after the click on the pscn at 2 s";
    lab.To(300);
    EXPECT_TRUE(LampLitOver16Steps(lab)) << "and the current through the switch keeps it on";
    lab.To(380);
    EXPECT_FALSE(LampLitOver16Steps(lab)) << "off after the click on the nscn at 5.5 s";
    lab.To(580);
    EXPECT_FALSE(LampLitOver16Steps(lab)) << "and it stays off";
    lab.To(660);
    EXPECT_TRUE(LampLitOver16Steps(lab)) << "on again after the click at 10 s";
    lab.To(1480);
    EXPECT_TRUE(LampLitOver16Steps(lab)) << "and it stays on";
    lab.To(1560);
    EXPECT_FALSE(LampLitOver16Steps(lab)) << "off again after the click at 25 s";
    lab.To(3000);
    EXPECT_FALSE(LampLitOver16Steps(lab)) << "for good";
  }
}

}  // namespace sandfall::test
