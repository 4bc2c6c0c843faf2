// Powders (sand, stone): fall, slide to a free diagonal, and otherwise hold. Grains differ:
// a share of them (1 - friction) is round and also slips two cells sideways and one down
// (a knight's move), so it only rests on slopes under 26.6 degrees, while a rough grain rests on
// anything up to 45. A pile of the mixture stands at an angle in between, set by the data.
// A grain that lands rolls on down the slope with the speed it hit with, so a pile poured from
// a point spreads into a cone as it grows instead of rising as a spire.
// A grain that cannot move takes part in its material's at-rest reactions (sand soaks where it
// settles in water). A grain thrown by a blast flies on its own velocity until it hits
// something.
#include "motion.h"
#include "rules.h"
#include "step.h"

namespace sandfall::detail {
namespace {

/// Whether a rolling grain may pass from (x, y) to (x + dx, y + 1): the cell is empty, and it
/// does not squeeze between two solids that meet at a corner.
bool OpenDiagonal(StepContext& c, int x, int y, int dx) {
  return c.At(x + dx, y + 1).material == 0 &&
         !(c.PropsAt(x + dx, y).kind == Kind::kStatic && c.PropsAt(x, y + 1).kind == Kind::kStatic);
}

/// A grain that landed with `speed` (quarter cells per step) rolls on down the slope under it:
/// diagonally, or by a knight's move where the slope is shallower, in the direction it took
/// last (a new grain's is random), as far sideways as it would have fallen this step. It stops
/// where the ground levels out or falls away, and each step of rolling halves its speed.
/// Returns whether it moved; (x, y) is then where it is.
bool Roll(StepContext& c, int& x, int& y, int speed) {
  int left = c.fall_distance[speed];
  int dir = c.At(x, y).Right() ? 1 : -1;
  bool moved = false;
  while (left > 0) {
    int dx = 0;
    for (const int d : {dir, -dir}) {
      if (OpenDiagonal(c, x, y, d))
        dx = d;
      else if (left >= 2 && c.At(x + d, y).material == 0 && c.At(x + 2 * d, y + 1).material == 0)
        dx = 2 * d;
      if (dx != 0 || moved) break;  // once rolling, it keeps its direction
    }
    if (dx == 0) break;
    c.Swap(x, y, x + dx, y + 1);
    x += dx, ++y, left -= std::abs(dx), moved = true;
    dir = dx > 0 ? 1 : -1;
    if (c.At(x, y + 1).material == 0) break;  // over an edge: it falls from here
  }
  if (!moved) return false;
  Cell& self = c.At(x, y);
  self.state =
      static_cast<uint8_t>(dir > 0 ? self.state | Cell::kRight : self.state & ~Cell::kRight);
  self.SetSpeed(speed / 2);
  return true;
}

/// Cells a velocity of `v` quarter cells per step (signed) moves on step `step`: over four
/// steps they add up to v, as FallDistance() spreads a fall.
int FlightCells(int v, uint64_t step) {
  const int phase = static_cast<int>(step & 3);
  return (((phase + 1) * v) >> 2) - ((phase * v) >> 2);  // >> floors negatives too
}

/// Share of the wind's speed by which the wind a light grain in flight meets gusts, either way
/// on each axis, at random each step: eddies far finer than an air cell, which scatter a lifted
/// cloud up and down as well as along.
constexpr float kGust = 0.6f;

/// `value` rounded down or up at random, in proportion to how near it is to each.
int RoundAtRandom(StepContext& c, float value) {
  const float low = std::floor(value);
  return static_cast<int>(low) + (c.rng.Bits16() < static_cast<uint32_t>((value - low) * 65536.0f));
}

/// A light grain in flight (flight_drag) is slowed or sped towards the wind around it, gusts and
/// all; with gravity, it falls at about kGravity / flight_drag quarter cells a step in still air.
void Drag(StepContext& c, int x, int y, const Props& p, int& vx, int& vy) {
  float wx = 0.0f, wy = 0.0f;
  if (c.air != nullptr) {
    wx = 4.0f * c.air->WindX(x / kAirCell, y / kAirCell);  // quarter cells a step
    wy = 4.0f * c.air->WindY(x / kAirCell, y / kAirCell);
  }
  const float gust = kGust * (std::abs(wx) + std::abs(wy));
  if (gust > 0.0f) {
    wx += gust * (static_cast<float>(c.rng.Bits16()) / 32768.0f - 1.0f);
    wy += gust * (static_cast<float>(c.rng.Bits16()) / 32768.0f - 1.0f);
  }
  vx += RoundAtRandom(c, p.flight_drag * (wx - static_cast<float>(vx)));
  vy += RoundAtRandom(c, p.flight_drag * (wy - static_cast<float>(vy)));
}

/// A grain in flight: gravity pulls it down a little every step, and it moves cell by cell
/// along its velocity, no further on either axis than the reach allows. Once it flies
/// straight down it is an ordinary falling grain again. Behind a grain in flight it waits,
/// sharing its sideways speed with it; on anything else it lands, and rolls on with its speed.
void Fly(StepContext& c, int x, int y) {
  Cell& self = c.At(x, y);
  const Props& p = c.PropsOf(self);
  int vx = FlightVx(self), vy = std::min(FlightVy(self) + kGravity, kMaxFlight);
  if (p.flight_drag > 0.0f) Drag(c, x, y, p, vx, vy);
  c.DragAir(x, y, 0.25f * static_cast<float>(vx), 0.25f * static_cast<float>(vy));
  if (vx == 0 && vy >= 0) {
    Ground(self, std::min<int>(vy, p.terminal));
    c.Awake(x, y);
    return;
  }
  const int limit = c.Reach() - 1;
  const int mx = std::clamp(FlightCells(vx, c.step), -limit, limit);
  const int my = std::clamp(FlightCells(vy, c.step), -limit, limit);
  const int n = std::max(std::abs(mx), std::abs(my));
  int cx = x, cy = y;
  Cell* blocker = nullptr;
  for (int i = 1; i <= n; ++i) {
    // Along the line, rounded to the nearest cell.
    const int tx = x + (2 * mx * i + (mx < 0 ? -n : n)) / (2 * n);
    const int ty = y + (2 * my * i + (my < 0 ? -n : n)) / (2 * n);
    Cell& to = c.At(tx, ty);
    if (to.material != 0 || (tx != cx && ty != cy && c.PropsAt(tx, cy).kind == Kind::kStatic &&
                             c.PropsAt(cx, ty).kind == Kind::kStatic)) {
      blocker = &to;
      break;
    }
    c.Swap(cx, cy, tx, ty);
    cx = tx, cy = ty;
  }
  Cell& grain = c.At(cx, cy);
  c.Awake(cx, cy);
  if (blocker == nullptr) {
    Launch(grain, vx, vy);
    return;
  }
  if (c.PropsOf(*blocker).kind == Kind::kPowder && Flying(*blocker)) {
    Launch(grain, vx / 2, vy);  // they share their sideways speed
    return;
  }
  grain.state =
      static_cast<uint8_t>(vx > 0 ? grain.state | Cell::kRight : grain.state & ~Cell::kRight);
  Ground(grain, std::min<int>(std::max(std::abs(vx), std::abs(vy)), p.terminal));
}

}  // namespace

void UpdatePowder(StepContext& c, int x, int y) {
  if (Flying(c.At(x, y))) {
    Fly(c, x, y);
    return;
  }
  // The speed it comes with: Grounded and FallDown stop it, but a grain that lands rolls on.
  const int speed = c.At(x, y).Speed();
  if (!Grounded(c, x, y)) {
    if (FallDown(c, x, y) != Fall::kBlocked) return;
    if (speed > 0 ? Roll(c, x, y, speed) : SlideDiagonal(c, x, y) != Fall::kBlocked) return;
  } else if (speed > 0 && Roll(c, x, y, speed)) {
    return;
  }
  Cell& self = c.At(x, y);
  const Props& p = c.PropsOf(self);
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
