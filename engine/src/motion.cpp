// Motion shared by powders and liquids: falling under gravity and sliding off diagonals.
#include "motion.h"
#include "rules.h"
#include "step.h"

namespace sandfall::detail {

Fall FallDown(StepContext& c, int& x, int& y) {
  Cell& self = c.At(x, y);
  const Cell& below = c.At(x, y + 1);
  if (below.material != 0) {
    if (self.Speed() != 0) {
      self.SetSpeed(0);
      c.Awake(x, y);
    }
    // Sinking into a lighter fluid: one cell, with a chance, and the fluid's drag stops it.
    Chance chance = c.tables.Sink(self.material, below.material);
    if (chance == kNever) return Fall::kBlocked;
    if (!SinkInto(c.rng, chance, c.grid.Ref(x, y), c.grid.stride)) {
      c.Awake(x, y);
      return Fall::kHeld;
    }
    c.Changed(x, y, x, y + 1);
    ++y;
    return Fall::kMoved;
  }
  FreeFall(c, x, y);
  return Fall::kMoved;
}

Fall SlideDiagonal(StepContext& c, int& x, int& y) {
  Cell& self = c.At(x, y);
  const int first = c.rng.Bit() ? 1 : -1;
  bool held = false;
  const Chance slide = c.PropsOf(self).slide;
  for (int dx : {first, -first}) {
    const Cell& target = c.At(x + dx, y + 1);
    Chance chance = c.tables.Sink(self.material, target.material);
    if (chance == kNever) continue;
    // Never squeeze between two walls touching at a corner.
    if (c.PropsAt(x + dx, y).kind == Kind::kStatic && c.PropsAt(x, y + 1).kind == Kind::kStatic)
      continue;
    if (!c.rng.Roll(chance) || !c.rng.Roll(slide)) {
      held = true;
      continue;
    }
    if (target.material != 0) self.SetSpeed(0);
    self.state =
        static_cast<uint8_t>(dx > 0 ? self.state | Cell::kRight : self.state & ~Cell::kRight);
    c.Swap(x, y, x + dx, y + 1);
    x += dx;
    ++y;
    return Fall::kMoved;
  }
  if (held) {
    c.Awake(x, y);
    return Fall::kHeld;
  }
  return Fall::kBlocked;
}

}  // namespace sandfall::detail
