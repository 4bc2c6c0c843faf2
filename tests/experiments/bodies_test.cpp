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

}  // namespace
}  // namespace sandfall::test
