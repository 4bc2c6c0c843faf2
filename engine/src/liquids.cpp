// Liquids (water, oil, cement): fall, slide, then spread sideways up to their dispersion,
// always towards a nearby drop, and otherwise wander for a while after they last fell. The
// wandering is what levels a pool; its end is what lets a pool come to rest.
#include "motion.h"
#include "rules.h"
#include "step.h"

namespace sandfall::detail {
namespace {

/// One more step without falling. A burning liquid keeps its burn time in the timer instead.
void Calm(StepContext& c, int x, int y, Cell& self, const Props& p) {
  if (self.Burning() || self.timer >= p.calm_limit) return;
  ++self.timer;
  c.Awake(x, y);
}

void JustFell(Cell& self) {
  if (!self.Burning()) self.timer = 0;
}

/// Spreads sideways; returns true if the particle moved or is held by its viscosity. It goes
/// to the nearest drop (a cell it spreads into with one below it spreads into as well; so a
/// pool levels out under smoke and steam as under air) within its dispersion, or, while it
/// wanders, as far as it can in the direction it last took. Into a lighter liquid it moves as
/// often as it would sink through it.
bool Spread(StepContext& c, int x, int y, Cell& self, const Props& p) {
  const int pref = self.Right() ? 1 : -1;
  int free[2] = {0, 0}, drop[2] = {0, 0};
  for (int i = 0; i < 2; ++i) {
    const int dx = i == 0 ? pref : -pref;
    for (int k = 1; k <= p.dispersion; ++k) {
      const Cell& side = c.At(x + dx * k, y);
      if (!c.tables.SpreadsInto(self.material, side.material)) break;
      free[i] = k;
      if (c.tables.SpreadsInto(self.material, c.At(x + dx * k, y + 1).material)) {
        drop[i] = k;
        break;
      }
    }
  }
  // A particle alone on the surface, or one of two, never settles: it slides along until it
  // is one of a run of three or more, or meets a wall, so a pool's top row, if it is not full,
  // lies in runs and not a frozen fringe of single cells.
  bool wandering = self.Burning() || self.timer < p.settle_time;
  if (!wandering && (free[0] > 0 || free[1] > 0) && c.PropsAt(x, y - 1).airy) {
    wandering = free[0] > 0 && free[1] > 0;
    for (const int dx : {-1, 1})
      wandering =
          wandering ||
          (free[dx == pref ? 1 : 0] > 0 && c.At(x + dx, y).material == self.material &&
           !c.tables.stops_spread[c.At(x + 2 * dx, y).material] && c.PropsAt(x + dx, y - 1).airy);
  }
  int side = -1, distance = 0;
  if (drop[0] > 0 && (drop[1] == 0 || drop[0] <= drop[1])) {
    side = 0, distance = drop[0];
  } else if (drop[1] > 0) {
    side = 1, distance = drop[1];
  } else if (wandering && free[0] > 0) {
    side = 0, distance = free[0];
  } else if (wandering && free[1] > 0) {
    side = 1, distance = free[1];
  }
  if (side < 0 || distance == 0) {
    // Boxed in on both sides, it has nowhere to wander: it is done wandering at once (a
    // neighbour that moves away wakes it again).
    if (free[0] == 0 && free[1] == 0 && !self.Burning() && self.timer < p.settle_time) {
      self.timer = p.settle_time;
      c.Awake(x, y);
    }
    return false;
  }
  const int dx = side == 0 ? pref : -pref;
  const uint8_t into = c.At(x + dx * distance, y).material;
  if ((p.viscosity != kNever && c.rng.Roll(p.viscosity)) ||
      (c.tables.stops_spread[into] && !c.rng.Roll(c.tables.Sink(self.material, into)))) {
    // Held back by its viscosity, or by the liquid it pushes aside, it is still flowing, only
    // slower: the wait is no rest, and it does not count towards settling.
    c.Awake(x, y);
    return true;
  }
  self.state =
      static_cast<uint8_t>(dx > 0 ? self.state | Cell::kRight : self.state & ~Cell::kRight);
  if (!self.Burning() && self.timer < p.calm_limit) ++self.timer;
  const uint8_t material = self.material;
  const int calm = self.Burning() ? 0 : self.timer;
  c.Swap(x, y, x + dx * distance, y);
  WakeAround(c, x, y, material, calm + 1);
  return true;
}

/// Falls or slides if it can; returns true if the particle moved or is held by drag.
bool FallOrSlide(StepContext& c, int x, int y) {
  const int x0 = x, y0 = y;
  const uint8_t material = c.At(x, y).material;
  switch (FallDown(c, x, y)) {
    case Fall::kMoved: {
      Cell& self = c.At(x, y);
      JustFell(self);
      WakeAround(c, x0, y0, material, 1);
      return true;
    }
    case Fall::kHeld:
      return true;
    case Fall::kBlocked:
      break;
  }
  switch (SlideDiagonal(c, x, y)) {
    case Fall::kMoved: {
      Cell& self = c.At(x, y);
      JustFell(self);
      self.SetSpeed(0);
      WakeAround(c, x0, y0, material, 1);
      return true;
    }
    case Fall::kHeld:
      return true;
    case Fall::kBlocked:
      break;
  }
  return false;
}

}  // namespace

void UpdateLiquid(StepContext& c, int x, int y) {
  if (!Grounded(c, x, y)) {
    if (FallOrSlide(c, x, y)) return;
  }
  Cell& self = c.At(x, y);
  const Props& p = c.PropsOf(self);
  if (Spread(c, x, y, self, p)) return;
  // At rest here.
  if (p.cure_time > 0 && !self.Burning() && self.timer >= p.cure_time) {
    if (c.rng.Roll(ToChance(kCureChance))) {
      Cell set = c.Fresh(p.cures_into);
      set.shade = self.shade;
      c.Replace(x, y, set);
    } else {
      c.Awake(x, y);
    }
    return;
  }
  Calm(c, x, y, self, p);
}

}  // namespace sandfall::detail
