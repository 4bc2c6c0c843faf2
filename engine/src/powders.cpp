// Powders (sand, stone): fall, slide to a free diagonal, and roll on with the speed they land
// with until friction stops them. Rolling is what brings a pile below 45 degrees.
#include "step.h"

namespace sandfall::detail {

void UpdatePowder(StepContext& c, int x, int y) {
  if (FallDown(c, x, y) != Fall::kBlocked) return;
  const int speed = c.At(x, y).Speed();
  const int friction = c.P(c.At(x, y)).friction;
  const int left = std::max(0, speed - friction);
  switch (SlideDiagonal(c, x, y)) {
    case Fall::kMoved:
      c.At(x, y).SetSpeed(left);
      return;
    case Fall::kHeld:
      return;
    case Fall::kBlocked:
      break;
  }
  if (speed == 0) return;
  Cell& self = c.At(x, y);
  const int dx = self.Right() ? 1 : -1;
  if (left > 0 && c.At(x + dx, y).material == 0) {
    self.SetSpeed(left);
    c.Swap(x, y, x + dx, y);
    return;
  }
  self.SetSpeed(0);
  c.Awake(x, y);
}

}  // namespace sandfall::detail
