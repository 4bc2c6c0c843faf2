// Shatter: how hard an impact a rigid body took in a step and where, and how a brittle body
// breaks from it: pieces along cracks that run out from the point of impact, powder there.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "bodies/mask.h"
#include "bodies/physics.h"

namespace sandfall::bodies {

/// The hardest knock a body's cells took in one step.
struct Impact {
  float speed = 0.0f;  ///< cells/step: the largest change of velocity of one cell, gravity aside
  float x = 0.0f;      ///< grid cells: the middle of the cells that took it (the point hit)
  float y = 0.0f;
  float nx = 0.0f;  ///< the way it pushed the body (a unit vector; up for a landing)
  float ny = 0.0f;
};

/// The impact a body whose cells are at `cells` (grid cells, after the step) took in the step
/// from `before` to `after`; `gravity` (cells/step^2, down) is what the step adds by itself.
Impact FindImpact(std::span<const Point> cells, const BodyState& before, const BodyState& after,
                  float gravity);

/// An impact of `speed` where another body struck at (x, y) (grid cells), pushing the body of
/// `cells` away from there.
Impact StruckAt(std::span<const Point> cells, float speed, float x, float y);

/// Per cell of Crack's input: whether it breaks at this impact, and may turn to powder.
inline constexpr uint8_t kBreaks = 1 << 0;
inline constexpr uint8_t kPowders = 1 << 1;
/// Crack's label for a cell that turns into its powder.
inline constexpr int32_t kPowder = -1;

/// The fewest cells of a body that breaks: a smaller shard survives any impact.
inline constexpr int kMinShatterCells = 8;

/// How a body breaks at `impact`, `severity` times as hard as its cells can take (1 or more):
/// per cell of `cells` (grid cells), 0 for a cell that does not break (`flags` without
/// kBreaks), kPowder for one near the point of impact (with kPowders), else the shard it goes
/// with, from 1. Harder impacts make more shards and more powder. The same `seed` gives the
/// same cracks.
std::vector<int32_t> Crack(std::span<const Point> cells, std::span<const uint8_t> flags,
                           const Impact& impact, float severity, uint64_t seed);

/// The velocity (cells/step) a shard of `cells` (grid cells) flies off with on top of its
/// parent's: away from the point of impact and back the way the impact pushed, shares of the
/// impact's speed, a little different for each shard of the same `seed`.
void Spread(std::span<const Point> cells, const Impact& impact, uint64_t seed, float& vx,
            float& vy);

}  // namespace sandfall::bodies
