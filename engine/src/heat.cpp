// Heat: neighbours exchange heat in pairs, so the total is kept; temperatures change phases,
// set things alight, and blasts throw particles outward.
//
// Each cell, empty or not, exchanges with the cell to its right and the one below it, once a
// step, after the band's particles have moved. A pair whose flow would be under kHeatQuantum
// counts as even and is left alone, which is what lets a settled world sleep: a cell outside
// every marked rectangle has no uneven pair, because every change of temperature marks the
// cells around it like any other change.
#include <cmath>

#include "motion.h"
#include "rules.h"
#include "step.h"

namespace sandfall::detail {
namespace {

/// Evens out the temperatures of (ax, ay) and (bx, by) by their conductance; true if it did.
inline bool Exchange(StepContext& c, int ax, int ay, int bx, int by) {
  float& ta = c.Temperature(ax, ay);
  float& tb = c.Temperature(bx, by);
  if (ta == tb) return false;
  const uint8_t ma = c.At(ax, ay).material, mb = c.At(bx, by).material;
  const float d = c.tables.Sensed(ma, ta) - c.tables.Sensed(mb, tb);
  if (d == 0.0f) return false;
  const size_t k = ma * 256u + mb;
  const float wa = c.tables.heat_a[k], wb = c.tables.heat_b[k];
  if (std::abs(d) * (wa + wb) < kHeatQuantum) return false;
  // A heater or cooler holds its temperature whatever it gives or takes.
  if (!c.tables.props[ma].holds) ta -= d * wa;
  if (!c.tables.props[mb].holds) tb += d * wb;
  c.Changed(ax, ay, bx, by);
  return true;
}

/// Cells straight above a particle that a gas it gives off may push up to make room for itself.
constexpr int kBubbleReach = 64;

/// The row of the first empty cell straight above (x, y), at most `reach` rows up, over nothing but
/// loose particles (powders and liquids) and, if `through_gas`, gases and flames (airy cells);
/// `loose` is set to how many loose particles lie between. -1 if there is no such cell.
int EmptyOverLoose(StepContext& c, int x, int y, int reach, bool through_gas, int& loose) {
  loose = 0;
  for (int top = y - 1; top >= y - reach; --top) {
    const Cell& cell = c.At(x, top);
    if (cell.material == 0) return top;
    if (cell.material == kEdge) return -1;
    const Props& p = c.PropsOf(cell);
    if (p.kind == Kind::kPowder || p.kind == Kind::kLiquid)
      ++loose;
    else if (!(through_gas && p.airy))
      return -1;
  }
  return -1;
}

/// Makes room for a gas given off at (x, y) by a change of phase: a free neighbour (the first
/// from a random one), or else, above it, the column of loose particles (powder and liquid) up
/// to the first free cell, which is pushed up by one cell, as a bubble lifts what is over it.
/// Returns the cell for the gas, or false if there is no room: the change then waits.
bool RoomToGiveOff(StepContext& c, int x, int y, int& gx, int& gy) {
  const int start = c.rng.Range(0, 3);
  for (int i = 0; i < 4; ++i) {
    const auto& d = kNeighbours[(start + i) & 3];
    if (c.At(x + d[0], y + d[1]).material != 0) continue;
    gx = x + d[0], gy = y + d[1];
    return true;
  }
  int loose = 0;
  const int top = EmptyOverLoose(c, x, y, kBubbleReach, false, loose);
  if (top < 0) return false;
  for (int k = top; k < y - 1; ++k) c.Swap(x, k, x, k + 1);
  gx = x, gy = y - 1;
  return true;
}

}  // namespace

bool HeatRules(StepContext& c, int x, int y) {
  Cell& self = c.At(x, y);
  const Props& p = c.PropsOf(self);
  float& t = c.Temperature(x, y);
  // Each change draws from the cell's own stream: it may happen while another cell is updated.
  if (t >= p.hot_at) {
    c.BeginHeat(x, y);
    if (p.hot_emits != 0) {
      // What it gives off takes a cell of its own: mass is never lost, so with no room the
      // change waits.
      int gx = 0, gy = 0;
      if (!RoomToGiveOff(c, x, y, gx, gy)) return false;
      c.Temperature(gx, gy) = t - p.hot_latent;
      c.Become(gx, gy, p.hot_emits);
    }
    t -= p.hot_latent;
    c.Become(x, y, p.hot_into);
    return true;
  }
  if (t <= p.cold_at) {
    c.BeginHeat(x, y);
    t += p.cold_latent;
    c.Become(x, y, p.cold_into);
    return true;
  }
  if (t >= p.ignites_at && !self.Burning() && (p.flammable || p.behavior == Behavior::kExplode)) {
    // Catching fire needs air (or a flame) beside it, or to be a gas: hot wood under water
    // stays out. What explodes carries what it burns with. Something beside it hotter than its
    // own flames (lava on a wooden floor) lights it even with no air: it then smoulders, and
    // sets alight the neighbours that have air.
    if (p.kind != Kind::kGas && p.behavior != Behavior::kExplode && !HasAir(c, x, y)) {
      bool aglow = false;
      for (const auto& d : kNeighbours)
        aglow = aglow || c.Temperature(x + d[0], y + d[1]) >= p.burn_temperature;
      if (!aglow) return false;
    }
    c.BeginHeat(x, y);
    Kindle(c, x, y);
  }
  return false;
}

void UpdateHeat(StepContext& c, int x, int y) {
  const uint8_t m = c.At(x, y).material;
  float& t = c.Temperature(x, y);
  if (!c.tables.HeatCalm(m, t)) {
    const Props& p = c.tables.props[m];
    if (p.holds) {
      t = p.temperature;
      c.Changed(x, y, x, y);
    } else if (p.ambient > 0.0f) {
      // Back towards its own temperature, exactly there once the step would be too small to
      // matter (the cell can then sleep).
      const float d = p.temperature - t;
      t = std::abs(d * p.ambient) < kHeatQuantum ? p.temperature : t + d * p.ambient;
      c.Changed(x, y, x, y);
      HeatRules(c, x, y);
    } else {
      HeatRules(c, x, y);
    }
  }
  if (Exchange(c, x, y, x + 1, y)) {
    HeatRules(c, x, y);
    HeatRules(c, x + 1, y);
  }
  if (Exchange(c, x, y, x, y + 1)) {
    HeatRules(c, x, y);
    HeatRules(c, x, y + 1);
  }
}

namespace {

/// How far from its centre a blast moves anything, cells: within the reach of a stripe's
/// writes (kMaxReach), so two stripes of a pass never touch the same cell.
constexpr int kBlastReach = kMaxReach - 2;

/// Cells a blast's push moves the loose ground along a ray at most.
constexpr int kBlastShove = 3;

/// The push of a blast at (x, y) along the ray towards (dx, dy) (at distance `d`): the gas has to
/// go somewhere, and it goes where the way out is shortest. If the ray reaches free cells (air,
/// gas or flame) within kBlastReach over nothing but loose particles (powders and liquids), the
/// column of them moves outward by up to kBlastShove cells, as far as the free cells let it, its
/// grains thrown into flight along the ray (faster the shorter the way out), and the cells it
/// leaves by the centre fill with flame. A charge under a shallow cover so blows it out in a
/// crater of flying sand; deeper, the heave (below) lifts and throws it.
void Push(StepContext& c, int x, int y, int dx, int dy, float d, float heat) {
  int path[kBlastReach][2];
  int n = 0, first_free = -1, room = 0;
  for (int k = 1; k <= kBlastReach && room < kBlastShove; ++k) {
    const int px = x + static_cast<int>(std::lround(static_cast<float>(dx * k) / d));
    const int py = y + static_cast<int>(std::lround(static_cast<float>(dy * k) / d));
    if (n > 0 && path[n - 1][0] == px && path[n - 1][1] == py) continue;
    const Cell& cell = c.At(px, py);
    const Props& cp = c.PropsOf(cell);
    if (first_free < 0) {
      if (cell.material == kEdge || cp.kind == Kind::kStatic) return;
      if (cp.airy) {
        if (n == 0) return;  // open air beside the charge: the flash has it
        first_free = n;
      }
    } else if (!cp.airy) {
      break;
    }
    if (first_free >= 0) ++room;
    path[n][0] = px, path[n][1] = py, ++n;
  }
  if (first_free < 0) return;
  const int shove = room;
  const float s = static_cast<float>(kMaxFlight) *
                  (1.0f - 0.3f * static_cast<float>(first_free) / static_cast<float>(kBlastReach));
  const int vx = static_cast<int>(std::lround(s * static_cast<float>(dx) / d));
  const int vy = static_cast<int>(std::lround(s * static_cast<float>(dy) / d));
  for (int i = first_free - 1; i >= 0; --i) {
    c.Swap(path[i][0], path[i][1], path[i + shove][0], path[i + shove][1]);
    Cell& moved = c.At(path[i + shove][0], path[i + shove][1]);
    if (c.PropsOf(moved).kind == Kind::kPowder && !moved.Burning()) Launch(moved, vx, vy);
  }
  for (int i = 0; i < shove; ++i) {
    const int fx = path[i][0], fy = path[i][1];
    if (c.At(fx, fy).material != 0) continue;
    c.Spawn(fx, fy, c.tables.fire);
    c.Temperature(fx, fy) = std::max(c.Temperature(fx, fy), heat);
  }
}

/// Rows of loose cover over a buried blast that its gas heaves, at most.
constexpr int kHeaveReach = 64;

/// The heave of a blast at (x, y): the gas it burns into wants room, and takes it by lifting the
/// loose cover over it: the column of powders and liquids above it, with the pockets of gas and
/// flame trapped in it, up to the first empty cell (within kHeaveReach), is lifted a cell, and
/// its grains are thrown upward, the faster the thinner the cover. A big charge so lifts a mound,
/// its gas bubbling up through it, and throws the top of it into the air; under cover deeper
/// than kHeaveReach, or under anything static, it only opens a cave. Writes only the blast's own
/// column, within its stripe.
void Heave(StepContext& c, int x, int y) {
  int cover = 0;
  const int top = EmptyOverLoose(c, x, y, kHeaveReach, true, cover);
  if (top < 0 || cover == 0) return;
  const int s = kMaxFlight * (kHeaveReach - cover) / kHeaveReach;
  for (int k = top; k < y - 1; ++k) {
    c.Swap(x, k, x, k + 1);
    Cell& moved = c.At(x, k);
    if (c.PropsOf(moved).kind == Kind::kPowder && !moved.Burning())
      Launch(moved, c.rng.Range(-1, 1), -s);
  }
  c.Changed(x, top, x, y);
}

}  // namespace

BehaviorProblem CheckExplosive(const MaterialDef& m) {
  if (m.flammability <= 0.0f && m.ignites_at >= kNoTemperature)
    return {"behavior", "explode needs flammability or ignites_at: it goes off on catching fire"};
  if (m.blast_radius < 1 || m.blast_radius > 10)
    return {"blast_radius", "explode needs a blast_radius between 1 and 10 cells"};
  return {};
}

bool UpdateExplosive(StepContext& c, int x, int y) {
  if (!c.At(x, y).Burning()) return false;  // until it catches fire it is what its kind is
  Explode(c, x, y);
  return true;
}

void Explode(StepContext& c, int x, int y) {
  const Props& p = c.PropsAt(x, y);
  const int r = p.blast;
  const float heat = p.burn_temperature;
  c.GiveAir(x, y, p.blast_pressure);  // the gas it burns into wants room: a pressure wave
  c.Spawn(x, y, c.tables.fire);
  c.Temperature(x, y) = std::max(c.Temperature(x, y), heat);
  // The flash, furthest first: it sets off the charge around it, kindles what burns and fills
  // the air with flame. It heats only the air: it is over before a grain or a wall beside it
  // warms through (sand beside a charge does not turn to glass).
  for (const auto& [dx, dy] : c.tables.blasts[static_cast<size_t>(r)]) {
    const int nx = x + dx, ny = y + dy;
    Cell& n = c.At(nx, ny);
    if (n.material == kEdge) continue;
    const Props& np = c.PropsOf(n);
    const float dist = std::sqrt(static_cast<float>(dx * dx + dy * dy));
    const float near = 1.0f - dist / static_cast<float>(r + 1);
    if (np.airy) c.Temperature(nx, ny) = std::max(c.Temperature(nx, ny), heat * near);
    if (np.behavior == Behavior::kExplode) {
      if (!n.Burning()) Kindle(c, nx, ny);  // sets off its neighbours next step
    } else if (np.kind == Kind::kPowder && !n.Burning() && !c.Moved(nx, ny)) {
      // In the open, thrown into flight outward and a little upward, the nearest fastest.
      const float s = static_cast<float>(kMaxFlight) * (0.4f + 0.6f * near);
      Launch(n, static_cast<int>(std::lround(s * static_cast<float>(dx) / dist)),
             static_cast<int>(std::lround(s * static_cast<float>(dy) / dist - s / 3.0f)));
    } else if ((np.kind == Kind::kLiquid || np.kind == Kind::kGas) && !c.Moved(nx, ny)) {
      // Thrown outward along its ray, as far as the free cells beyond it let it, up to three
      // cells past the blast's edge (the furthest cells go first and make room).
      const int push = std::max(1, r + 3 - static_cast<int>(dist) - c.rng.Range(0, 1));
      int tx = -1, ty = -1;
      for (int s = 1; s <= push; ++s) {
        const float k = (dist + static_cast<float>(s)) / dist;
        const int px = x + static_cast<int>(std::lround(static_cast<float>(dx) * k));
        const int py = y + static_cast<int>(std::lround(static_cast<float>(dy) * k));
        if (c.At(px, py).material != 0) break;
        tx = px, ty = py;
      }
      if (tx >= 0) c.Swap(nx, ny, tx, ty);
    } else if (n.material == 0 && dist < 0.7f * static_cast<float>(r) && c.rng.Bit()) {
      c.Spawn(nx, ny, c.tables.fire);
      c.Temperature(nx, ny) = std::max(c.Temperature(nx, ny), heat * near);
    } else if (np.flammable && !n.Burning()) {
      Kindle(c, nx, ny);
    }
  }
  // The push, along a ray to each cell of the blast's rim, and the heave.
  for (const auto& [dx, dy] : c.tables.blasts[static_cast<size_t>(r)]) {
    const int d2 = dx * dx + dy * dy;
    if (d2 <= (r - 1) * (r - 1) + (r - 1)) break;  // the rim comes first: the furthest
    Push(c, x, y, dx, dy, std::sqrt(static_cast<float>(d2)), heat);
  }
  Heave(c, x, y);
  c.Changed(x - kBlastReach, y - kBlastReach, x + kBlastReach, y + kBlastReach);
}

}  // namespace sandfall::detail
