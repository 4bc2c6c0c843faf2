// Fire and burning: what burns gives off heat as long as it has air, throws flames that carry
// some of that heat up and away, sets its flammable neighbours alight, and burns out into its
// product, or goes out when it is smothered or cooled below its ignition point; and the pairwise
// reactions of the table.
//
// A flame is a hot gas: it rises, warms what it touches and is quenched by water. A burning
// particle (oil, wood) is not a flame: it keeps its density and its kind's motion, reacts as its
// own material does, and water puts it out by cooling it and by keeping the air from it. Every
// degree a fire adds to the world comes out of the heat its fuel holds (burn_heat).
#include <algorithm>

#include "motion.h"
#include "rules.h"
#include "step.h"

namespace sandfall::detail {
namespace {

/// Sets the flammable neighbours of (x, y) alight, each by its flammability, where it has air.
void Ignite(StepContext& c, int x, int y) {
  for (const auto& d : kNeighbours) {
    const int nx = x + d[0], ny = y + d[1];
    const Cell& n = c.At(nx, ny);
    const Props& np = c.PropsOf(n);
    if (!np.flammable || n.Burning()) continue;
    if (!c.rng.Roll(np.flammability) || !HasAir(c, nx, ny)) continue;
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

bool HasAir(StepContext& c, int x, int y) {
  for (const auto& d : kNeighbours)
    if (c.PropsAt(x + d[0], y + d[1]).airy) return true;
  return false;
}

void Kindle(StepContext& c, int x, int y) {
  Cell& self = c.At(x, y);
  const Props& p = c.PropsOf(self);
  if (p.kind == Kind::kPowder && Flying(self)) Ground(self, 0);  // the timer counts the burn now
  self.state |= Cell::kBurning;
  self.timer = 0;
  c.Changed(x, y, x, y);
}

namespace {

/// The first of `list` that a neighbour of (x, y) takes part in, if its roll succeeds.
bool React(StepContext& c, int x, int y, const std::vector<Reaction>& list) {
  const int start = c.rng.Range(0, 3);
  for (int i = 0; i < 4; ++i) {
    const auto& d = kNeighbours[(start + i) & 3];
    const int nx = x + d[0], ny = y + d[1];
    const uint8_t b = c.At(nx, ny).material;
    for (const Reaction& r : list) {
      if (r.b != b) continue;
      const float t = c.Temperature(x, y);
      if (t < r.min_t || t > r.max_t) break;
      if (!c.rng.Roll(r.chance)) {
        c.Awake(x, y);
        break;
      }
      if (r.b_into >= 0 && c.rng.Roll(r.b_chance)) c.Become(nx, ny, r.b_into);
      if (r.a_into >= 0) {
        c.Become(x, y, r.a_into);
        return true;
      }
      return false;
    }
  }
  return false;
}

}  // namespace

bool UpdateReactions(StepContext& c, int x, int y) {
  const std::vector<Reaction>& list = c.tables.reactions[c.At(x, y).material];
  return !list.empty() && React(c, x, y, list);
}

bool AtRest(StepContext& c, int x, int y) {
  const Cell& self = c.At(x, y);
  const std::vector<Reaction>& list = c.tables.at_rest[self.material];
  if (list.empty() || self.Burning()) return false;
  // Most grains at rest lie among their own kind: look for a partner before drawing anything.
  for (const auto& d : kNeighbours) {
    const uint8_t b = c.At(x + d[0], y + d[1]).material;
    for (const Reaction& r : list)
      if (r.b == b) return React(c, x, y, list);
  }
  return false;
}

namespace {

/// The heat of burning: the particle gives off its burn_heat for the step, warming itself, up to
/// the temperature its burning reaches (what would go further goes off unseen in the hot gas).
void GiveOffHeat(StepContext& c, int x, int y, const Props& p) {
  float& t = c.Temperature(x, y);
  if (t >= p.burn_temperature) return;
  t = std::min(p.burn_temperature, t + p.burn_heat / p.capacity);
  c.Changed(x, y, x, y);
}

/// Throws a flame from the burning particle at (x, y): up if it can, else to a side, else
/// below (the underside of a plank). The flame is the hot gas of the burning, as hot as the
/// particle, and the heat it takes (above the air it replaces) comes out of the particle.
void ThrowFlame(StepContext& c, int x, int y) {
  const int dx = c.rng.Range(-1, 1);
  const int side = c.rng.Bit() ? 1 : -1;
  const int spots[4][2] = {{x + dx, y - 1}, {x + side, y}, {x - side, y}, {x, y + 1}};
  for (const auto& s : spots) {
    if (c.At(s[0], s[1]).material != 0) continue;
    float& t = c.Temperature(x, y);
    const float air = c.Temperature(s[0], s[1]);
    const float flame_heat =
        c.tables.props[c.tables.fire].capacity * t - c.tables.props[0].capacity * air;
    c.Spawn(s[0], s[1], c.tables.fire);
    c.Temperature(s[0], s[1]) = t;
    if (flame_heat > 0.0f) t -= flame_heat / c.PropsAt(x, y).capacity;
    return;
  }
}

}  // namespace

namespace {

/// Puts the flame or burning particle at (x, y) out with the quencher beside it at (qx, qy)
/// (water): the quencher takes from it as much heat as would bring it to its boiling point, or,
/// if the other has less to give, the two end as warm as each other; a quencher brought to its
/// boiling point boils (water on embers hisses into steam and leaves them cool).
void Quench(StepContext& c, int x, int y, int qx, int qy) {
  if (c.At(x, y).Burning()) Extinguish(c, x, y);
  const Props& p = c.PropsAt(x, y);
  const Props& q = c.PropsAt(qx, qy);
  float& tp = c.Temperature(x, y);
  float& tq = c.Temperature(qx, qy);
  if (tp > tq) {
    const float even = (p.capacity * tp + q.capacity * tq) / (p.capacity + q.capacity);
    const float to = std::min(even, std::max(tq, q.hot_at));
    tp -= q.capacity * (to - tq) / p.capacity;
    tq = to;
    c.Changed(x, y, x, y);
    c.Changed(qx, qy, qx, qy);
    HeatRules(c, qx, qy);
  }
}

/// Whether a quencher beside the flame or burning particle at (x, y) put it out this step: each
/// one beside it rolls its own chance. A burning liquid floats on what would put it out (oil
/// burns on a pond): only a quencher poured over it puts it out.
bool Quenched(StepContext& c, int x, int y, const Props& p) {
  const int sides = p.kind == Kind::kLiquid ? 1 : 4;  // kNeighbours[0] is the one above
  for (int i = 0; i < sides; ++i) {
    const auto& d = kNeighbours[i];
    const int nx = x + d[0], ny = y + d[1];
    const Chance q = c.PropsAt(nx, ny).quenches;
    if (q == kNever || !c.rng.Roll(q)) continue;
    Quench(c, x, y, nx, ny);
    return true;
  }
  return false;
}

}  // namespace

bool UpdateBurning(StepContext& c, int x, int y) {
  Cell& self = c.At(x, y);
  const Props& p = c.PropsOf(self);
  c.Awake(x, y);
  if (Quenched(c, x, y, p)) return false;
  // Fire needs air: a particle with none beside it (buried in others, under water) gives off no
  // heat and is smothered; until then it smoulders, and sets alight the neighbours that have.
  if (!HasAir(c, x, y)) {
    if (c.rng.Roll(ToChance(kSmother))) {
      Extinguish(c, x, y);
      return false;
    }
    Ignite(c, x, y);
    return UpdateReactions(c, x, y);
  }
  GiveOffHeat(c, x, y, p);
  if (c.rng.Roll(p.burn_out)) {
    // Burnt out: what is left, or a last flame where the rest went up as gas.
    c.Become(x, y, c.rng.Roll(p.burn_yield) ? p.burns_into : c.tables.fire);
    return true;
  }
  Ignite(c, x, y);
  if (c.rng.Roll(p.flames)) ThrowFlame(c, x, y);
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
  const Props& p = c.PropsAt(x, y);
  c.HotGasPressure(x, y, p);
  if (Quenched(c, x, y, p)) {
    c.Become(x, y, p.decays_into);  // smoke, as hot as the quench left it
    return;
  }
  Ignite(c, x, y);
  if (UpdateReactions(c, x, y)) return;
  if (!Lick(c, x, y)) Buoyant(c, x, y);  // blocked above: it flickers aside
}

}  // namespace sandfall::detail
