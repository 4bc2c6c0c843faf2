// Fire and burning: flames rise and die, anything burning throws flames, sets its flammable
// neighbours alight and burns out into its product; and the pairwise reactions of the table.
#include "step.h"

namespace sandfall::detail {
namespace {

void Ignite(StepContext& c, int x, int y) {
  for (const auto& d : kNeighbours) {
    const int nx = x + d[0], ny = y + d[1];
    const Cell& n = c.At(nx, ny);
    const Props& np = c.PropsOf(n);
    if (!np.flammable || n.Burning()) continue;
    if (!c.rng.Roll(np.flammability)) continue;
    Kindle(c, nx, ny);
  }
}

void Extinguish(StepContext& c, int x, int y) {
  Cell& cell = c.At(x, y);
  cell.state &= static_cast<uint8_t>(~Cell::kBurning);
  cell.timer = 0;
  c.Changed(x, y, x, y);
}

}  // namespace

void Kindle(StepContext& c, int x, int y) {
  Cell& self = c.At(x, y);
  const Props& p = c.PropsOf(self);
  if (p.kind == Kind::kPowder && Flying(self)) Ground(self, 0);  // the timer counts the burn now
  self.state |= Cell::kBurning;
  self.timer = static_cast<uint8_t>(c.rng.Range(p.burn_min, p.burn_max));
  c.Changed(x, y, x, y);
}

namespace {

/// Whether `cell` is a burning particle other than a flame: in reactions it counts as fire.
bool Aflame(const StepContext& c, const Cell& cell) {
  return cell.Burning() && cell.material != c.tables.fire;
}

/// The first of `list` that a neighbour of (x, y) takes part in, if its roll succeeds.
bool React(StepContext& c, int x, int y, bool burning, const std::vector<Reaction>& list) {
  const int start = c.rng.Range(0, 3);
  for (int i = 0; i < 4; ++i) {
    const auto& d = kNeighbours[(start + i) & 3];
    const int nx = x + d[0], ny = y + d[1];
    Cell& n = c.At(nx, ny);
    const bool n_burning = Aflame(c, n);
    const uint8_t b = n_burning ? c.tables.fire : n.material;
    for (const Reaction& r : list) {
      if (r.b != b) continue;
      const float t = c.Temperature(x, y);
      if (t < r.min_t || t > r.max_t) break;
      if (!c.rng.Roll(r.chance)) {
        c.Awake(x, y);
        break;
      }
      if (r.b_into >= 0 && c.rng.Roll(r.b_chance)) {
        if (n_burning)
          Extinguish(c, nx, ny);
        else
          c.Become(nx, ny, r.b_into);
      }
      if (r.a_into >= 0) {
        if (burning) {
          Extinguish(c, x, y);
        } else {
          c.Become(x, y, r.a_into);
          return true;
        }
      }
      return false;
    }
  }
  return false;
}

}  // namespace

bool UpdateReactions(StepContext& c, int x, int y) {
  const Cell& self = c.At(x, y);
  const bool burning = Aflame(c, self);
  const std::vector<Reaction>& list = c.tables.reactions[burning ? c.tables.fire : self.material];
  return !list.empty() && React(c, x, y, burning, list);
}

bool AtRest(StepContext& c, int x, int y) {
  const Cell& self = c.At(x, y);
  const std::vector<Reaction>& list = c.tables.at_rest[self.material];
  if (list.empty() || self.Burning()) return false;
  // Most grains at rest lie among their own kind: look for a partner before drawing anything.
  for (const auto& d : kNeighbours) {
    const Cell& n = c.At(x + d[0], y + d[1]);
    const uint8_t b = Aflame(c, n) ? c.tables.fire : n.material;
    for (const Reaction& r : list)
      if (r.b == b) return React(c, x, y, false, list);
  }
  return false;
}

/// Burning gives off heat: the cell is kept at least at its burning temperature.
static void KeepHot(StepContext& c, int x, int y, const Props& p) {
  float& t = c.Temperature(x, y);
  if (t < p.burn_temperature) {
    t = p.burn_temperature;
    c.Changed(x, y, x, y);
  }
}

bool UpdateBurning(StepContext& c, int x, int y) {
  Cell& self = c.At(x, y);
  const Props& p = c.PropsOf(self);
  c.Awake(x, y);
  KeepHot(c, x, y, p);
  // Fire needs air: a particle buried in others, or under water, is smothered.
  bool air = false;
  for (const auto& d : kNeighbours) air = air || c.PropsAt(x + d[0], y + d[1]).airy;
  if (!air && c.rng.Roll(ToChance(kSmother))) {
    Extinguish(c, x, y);
    return false;
  }
  if (c.rng.Roll(p.burn_tick)) {
    if (self.timer <= 1) {
      // Burnt out: what is left, or a last flame where the rest went up as gas.
      c.Become(x, y, c.rng.Roll(p.burn_yield) ? p.burns_into : c.tables.fire);
      return true;
    }
    --self.timer;
  }
  Ignite(c, x, y);
  if (c.rng.Roll(p.flames)) {
    // A flame goes up if it can, else to a side.
    const int dx = c.rng.Range(-1, 1);
    const int side = c.rng.Bit() ? 1 : -1;
    const int spots[3][2] = {{x + dx, y - 1}, {x + side, y}, {x - side, y}};
    for (const auto& s : spots) {
      if (c.At(s[0], s[1]).material != 0) continue;
      c.Spawn(s[0], s[1], c.tables.fire);
      break;
    }
  }
  return UpdateReactions(c, x, y);
}

namespace {

/// A flame licks upward: hot gas rises fast, so it goes up to two cells a step, straight up but
/// for a waver of a cell to one side one step in four (a flame that drifted as far sideways as
/// it rose would be a glowing cloud, not a tongue). It passes only through air and gases, by
/// the rise table's chance. Returns whether it moved; a flame held back stays awake.
constexpr int kFlameRise = 1;
bool Lick(StepContext& c, int x, int y) {
  const uint32_t r = c.rng.Bits16();
  const int waver = (r & 3) != 0 ? 0 : (r & 4) != 0 ? 1 : -1;
  bool moved = false, held = false;
  for (int s = 0; s < kFlameRise; ++s) {
    const int dx = s == 0 ? waver : 0;
    const Chance chance = c.tables.Rise(c.At(x, y).material, c.At(x + dx, y - 1).material);
    if (chance == kNever) break;
    if (dx != 0 && c.PropsAt(x + dx, y).kind == Kind::kStatic &&
        c.PropsAt(x, y - 1).kind == Kind::kStatic)
      break;
    if (!c.rng.Roll(chance)) {
      held = true;
      break;
    }
    c.Swap(x, y, x + dx, y - 1);
    x += dx, --y, moved = true;
  }
  if (!moved && held) c.Awake(x, y);
  return moved;
}

}  // namespace

void UpdateFire(StepContext& c, int x, int y) {
  if (AgeAndExpire(c, x, y)) return;
  KeepHot(c, x, y, c.PropsAt(x, y));
  Ignite(c, x, y);
  if (UpdateReactions(c, x, y)) return;
  if (!Lick(c, x, y)) Buoyant(c, x, y);  // blocked above: it flickers aside
}

}  // namespace sandfall::detail
