// Powders (sand, stone): fall, slide to a free diagonal, and otherwise hold. Grains differ:
// a share of them (1 - friction) is round and also slips two cells sideways and one down
// (a knight's move), so it only rests on slopes under 26.6 degrees, while a rough grain rests on
// anything up to 45. A pile of the mixture stands at an angle in between, set by the data.
// A grain that cannot move takes part in its material's at-rest reactions (sand soaks where it
// settles in water).
#include "step.h"

namespace sandfall::detail {

void UpdatePowder(StepContext& c, int x, int y) {
  if (!Grounded(c, x, y)) {
    if (FallDown(c, x, y) != Fall::kBlocked) return;
    if (SlideDiagonal(c, x, y) != Fall::kBlocked) return;
  }
  Cell& self = c.At(x, y);
  const Props& p = c.P(self);
  // Which grains are round is fixed per particle, by its shade.
  if (!RoundGrain(self, p)) {
    AtRest(c, x, y);
    return;
  }
  const int first = c.rng.Bit() ? 1 : -1;
  bool held = false;
  for (int dx : {first, -first}) {
    if (c.At(x + dx, y).material != 0 || c.At(x + 2 * dx, y + 1).material != 0) continue;
    if (!c.rng.Roll(p.slide)) {
      held = true;
      continue;
    }
    c.Swap(x, y, x + 2 * dx, y + 1);
    return;
  }
  if (held) c.Awake(x, y);
  AtRest(c, x, y);
}

}  // namespace sandfall::detail
