// The catalogue's experiments with rigid bodies (tools/experiments.h), each judged as a player
// would see it, at its usual size and at other sizes, depths and seeds.
#include <gtest/gtest.h>

#include <algorithm>
#include <climits>

#include "experiments.h"
#include "grid.h"

namespace sandfall::test {
namespace {

using experiments::Lab;
using Variant = experiments::Setup;  // (gtest's Test has a Setup of its own)

std::string Name(const Variant& s) {
  return std::to_string(s.width) + "x" + std::to_string(s.height) + ", depth " +
         std::to_string(s.depth) + ", seed " + std::to_string(s.seed);
}

std::string Label(const ::testing::TestParamInfo<Variant>& info) {
  return info.param.width == 0
             ? std::string("Usual")
             : "Width" + std::to_string(info.param.width) + "Depth" +
                   std::to_string(info.param.depth) + "Seed" + std::to_string(info.param.seed);
}

/// The top row of a body's cells.
int TopOf(const BodyInfo& b) {
  int top = INT_MAX;
  for (const BodyCell& c : b.cells) top = std::min(top, c.y);
  return top;
}

/// The bottom row of a body's cells.
int BottomOf(const BodyInfo& b) {
  int bottom = INT_MIN;
  for (const BodyCell& c : b.cells) bottom = std::max(bottom, c.y);
  return bottom;
}

// [SECTION] A bridge cut at both ends

class BridgeCutAtBothEnds : public ::testing::TestWithParam<Variant> {};

TEST_P(BridgeCutAtBothEnds, TheSpanFallsAsOnePiece) {
  Lab lab("bridge_cut_at_both_ends", GetParam());
  const Variant& s = lab.setup();
  const int floor = s.height - 4, deck = floor - 40;
  lab.To(59);
  EXPECT_EQ(lab.world.Bodies().size(), 0u) << Name(s);
  for (const uint64_t step : {62, 80, 120, 300}) {
    lab.To(step);
    const std::vector<BodyInfo> bodies = lab.world.Bodies();
    ASSERT_EQ(bodies.size(), 1u) << Name(s) << " at step " << step;
    EXPECT_EQ(bodies[0].cells.size(), static_cast<size_t>(s.depth) * 6) << Name(s);
  }
  EXPECT_GT(TopOf(lab.world.Bodies()[0]), deck + 20) << Name(s) << ": it fell";
}

INSTANTIATE_TEST_SUITE_P(Experiments, BridgeCutAtBothEnds,
                         ::testing::Values(Variant{}, Variant{600, 120, 570, 2},
                                           Variant{300, 120, 200, 3}),
                         Label);

// [SECTION] A block dropped onto a pane of glass

class BlockThroughAPane : public ::testing::TestWithParam<Variant> {};

TEST_P(BlockThroughAPane, ItBreaksThroughAndLandsOnTheFloorWhole) {
  Lab lab("block_through_a_pane", GetParam());
  const Variant& s = lab.setup();
  const int floor = s.height - 4, pane = floor - 30;
  const int64_t glass = Count(lab.world, "glass");
  lab.To(600);
  std::vector<BodyInfo> metal;
  for (const BodyInfo& b : lab.world.Bodies())
    if (lab.world.At(b.cells[0].x, b.cells[0].y).material == Id("metal")) metal.push_back(b);
  ASSERT_EQ(metal.size(), 1u) << Name(s) << ": the block is one body";
  EXPECT_EQ(metal[0].cells.size(), 100u) << Name(s) << ": the whole block";
  EXPECT_GT(TopOf(metal[0]), pane + 2) << Name(s) << ": it went through the pane";
  EXPECT_GE(BottomOf(metal[0]), floor - 2) << Name(s) << ": and lies on the floor";
  EXPECT_EQ(Count(lab.world, "glass") + Count(lab.world, "broken_glass"), glass)
      << Name(s) << ": the pane's cells are all there, whole or broken";
}

INSTANTIATE_TEST_SUITE_P(Experiments, BlockThroughAPane,
                         ::testing::Values(Variant{}, Variant{160, 160, 40, 4},
                                           Variant{160, 160, 16, 1}, Variant{160, 160, 16, 2},
                                           Variant{160, 160, 24, 2}, Variant{160, 160, 24, 5},
                                           Variant{160, 160, 80, 3}, Variant{160, 160, 80, 6}),
                         Label);

}  // namespace
}  // namespace sandfall::test
