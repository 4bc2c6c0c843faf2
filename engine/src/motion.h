// How powders and liquids move: falling, sinking, sliding and resting, shared by their rules
// (motion.cpp, powders.cpp, liquids.cpp).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "flight.h"
#include "step.h"

namespace sandfall::detail {

/// Whether a powder or liquid at (x, y) can neither fall, sink nor slide: the cell below it
/// and both below it diagonally hold what it cannot pass into. True of most particles in a
/// pile or a pool, and cheap: it draws no random numbers. Stops the particle if it was moving.
inline bool Grounded(StepContext& c, int x, int y) {
  Cell& self = c.At(x, y);
  const Chance* sink = c.tables.sink.data() + self.material * 256u;
  const Cell* below = &c.At(x, y + 1);
  static_assert(kNever == 0);
  if ((sink[below[0].material] | sink[below[-1].material] | sink[below[1].material]) != kNever)
    return false;
  if (self.Speed() != 0) {
    self.SetSpeed(0);
    c.Awake(x, y);
  }
  return true;
}

/// Whether a grain of a powder is round (slips down knight's moves) rather than rough: fixed per
/// particle, by its shade, for a share of `p.round_share` / 256 of them.
inline bool RoundGrain(const Cell& grain, const Props& p) {
  return ((grain.shade * 167u + 13u) & 0xFF) < p.round_share;
}

/// Falls from the cell at `p` into the empty cell below it, accelerating: the particle goes
/// cell by cell, so nothing is jumped over, up to `distance` cells; one still falling gains
/// speed, up to `terminal`, and one that catches up with a falling particle falls on behind it
/// at its speed. Moves with all its planes and flags both cells as moved; returns how far it
/// fell. The caller marks the change.
[[gnu::always_inline]] inline int FallInto(CellRef p, std::ptrdiff_t stride, int distance,
                                           int terminal) {
  int k = 1;
  const Cell* q = p.cell + 2 * stride;
  for (; k < distance && q->material == 0; q += stride) ++k;
  Cell& self = *p.cell;
  const int faster = std::min(self.Speed() + kGravity, terminal);
  // Stopped short by `q`: behind a particle that is falling too (the grain ahead in a stream) it
  // keeps up with it, no faster; on what rests (speed 0, as the world's edge) it lands, and keeps
  // the speed it hit with for one step: a grain rolls on with it (UpdatePowder).
  const int ahead = q->Speed();
  self.SetSpeed(k == distance || ahead == 0 ? faster : std::min(faster, ahead));
  p.SwapWith(k * stride);
  return k;
}

/// Sinks the particle at `p` one cell into the lighter fluid below it with `chance`, drawn from
/// `rng`: if it goes, swaps the two cells in every plane and flags both as moved. Returns
/// whether it went; the caller marks the change, or keeps the particle awake (it lost the roll).
[[gnu::always_inline]] inline bool SinkInto(CellRandom& rng, Chance chance, CellRef p,
                                            std::ptrdiff_t stride) {
  if (!rng.Roll(chance)) return false;
  p.SwapWith(stride);
  return true;
}

/// Falls from (x, y) into the empty cell below (FallInto); y is updated to where it is now.
[[gnu::always_inline]] inline void FreeFall(StepContext& c, int x, int& y) {
  const CellRef p = c.grid.Ref(x, y);
  const int k =
      FallInto(p, c.grid.stride, c.fall_distance[p.cell->Speed()], c.PropsOf(*p.cell).terminal);
  c.Changed(x, y, x, y + k);
  y += k;
}

/// A liquid particle of `material` that moved from (x, y), the cell at `gap`, leaves a gap: the
/// same liquid beside and above it wanders again, with its calm counter lowered to `calm` (one
/// more than the mover's). A plateau so erodes from its edge inwards; and since every wake hands
/// on a higher count, waves of wakes die out. The move marked the cells within reach of the gap
/// for the next step, so the woken ones need no marks of their own; and with none to make, the
/// wake takes no branch (the neighbours of a falling crowd are a random mix): every neighbour's
/// timer is written back, lowered or not.
[[gnu::always_inline]] inline void WakeAround(StepContext& c, Cell* gap, uint8_t material,
                                              int calm) {
  auto wake = [&](Cell& n) {
    const uint32_t timer = n.timer;
    const bool woken = (n.material == material) & !n.Burning() & (static_cast<int>(timer) > calm);
    // A select by mask: written as `woken ? calm : timer`, the compiler makes it a branch.
    const uint32_t mask = 0u - static_cast<uint32_t>(woken);
    n.timer = static_cast<uint8_t>((static_cast<uint32_t>(calm) & mask) | (timer & ~mask));
  };
  wake(gap[-1]);
  wake(gap[1]);
  wake(gap[-c.grid.stride]);
}
inline void WakeAround(StepContext& c, int x, int y, uint8_t material, int calm) {
  WakeAround(c, &c.At(x, y), material, calm);
}

/// How a falling particle fared this step.
enum class Fall { kBlocked, kHeld, kMoved };
/// Falls straight down, accelerating, or sinks into a lighter fluid below. Shared by powders
/// and liquids. On kMoved, (x, y) is updated to where the particle is now.
Fall FallDown(StepContext& c, int& x, int& y);
/// Slides to a free diagonal below, in random order. On kMoved, x and y are updated.
Fall SlideDiagonal(StepContext& c, int& x, int& y);

}  // namespace sandfall::detail
