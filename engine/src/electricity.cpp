// Electricity (electricity.h): pulses that run along conductors, the battery that feeds them
// and the spark that starts one, and what a pulse does where it passes: it lights what burns
// beside it, warms its conductor and flips a switch.
#include "electricity.h"
#include "rules.h"

#include <algorithm>

#include "world_impl.h"

namespace sandfall::detail {
namespace {

// The eight neighbours, clockwise from the one above: a pulse turns corners and follows a
// diagonal wire, but a gap of one cell stops it.
constexpr int kAround8[8][2] = {{0, -1}, {1, -1}, {1, 0},  {1, 1},
                                {0, 1},  {-1, 1}, {-1, 0}, {-1, -1}};

/// Sparks cell (nx, ny), a ready conductor: the pulse is in it from this step on.
void SparkCell(StepContext& c, int nx, int ny, const Props& np) {
  c.grid.charge.origin[c.grid.Index(nx, ny)] = Sparked(c.step);
  if (np.spark_heat > 0.0f) {
    float& t = c.Temperature(nx, ny);
    t = std::min(t + np.spark_heat, kMaxTemperature);
  }
  c.Changed(nx, ny, nx, ny);
}

/// Sparks the neighbours of (x, y), a cell of `from`; with `ignites`, also lights what burns.
int SparkFrom(StepContext& c, int x, int y, uint8_t from, bool ignites) {
  int sparks = 0;
  const bool from_switch = c.tables.props[from].toggled_by != kEdge;
  for (const auto& d : kAround8) {
    const int nx = x + d[0], ny = y + d[1];
    Cell& n = c.At(nx, ny);
    const Props& np = c.PropsOf(n);
    if (np.toggled_by == from) {
      // A switch flips, holding no charge: the pulse that flipped it goes no further.
      c.Become(nx, ny, np.toggles_into);
      c.grid.charge.origin[c.grid.Index(nx, ny)] = 0;
      continue;
    }
    if (np.conducts != kNever) {
      if (from_switch && np.flips_switches) continue;
      // Drawn whether or not the cell is ready, so a neighbour sparked first by another pulse
      // changes no other roll.
      const bool passes = c.rng.Roll(np.conducts);
      const uint32_t v = c.grid.charge.origin[c.grid.Index(nx, ny)];
      if (passes && np.no_spark_from != from && ChargeReady(v, c.step)) {
        SparkCell(c, nx, ny, np);
        ++sparks;
      }
      continue;
    }
    if (ignites && np.flammable && !n.Burning() && c.rng.Roll(np.flammability)) Kindle(c, nx, ny);
  }
  return sparks;
}

}  // namespace

int SparkAround(StepContext& c, int x, int y, uint8_t from) {
  return SparkFrom(c, x, y, from, true);
}

int UpdateCharge(StepContext& c, int x, int y) {
  uint32_t& v = c.grid.charge.origin[c.grid.Index(x, y)];
  const Cell& self = c.At(x, y);
  if (c.PropsOf(self).conducts == kNever) {
    v = 0;  // what held it no longer conducts (it burnt, melted, or moved away)
    return 0;
  }
  const int age = ChargeAge(v, c.step);
  if (age >= kReady) {
    v = 0;
    return 0;
  }
  v = kCharged | ((c.step & 1) != 0 ? kStamp : 0) | static_cast<uint32_t>(age);
  if (age == 1) {
    c.BeginCharge(x, y);
    SparkAround(c, x, y, self.material);
  }
  c.Awake(x, y);
  return 1;
}

BehaviorProblem CheckElectric(const MaterialDef& m) {
  if (m.kind != Kind::kStatic) return {"behavior", "batteries and sparks must be static"};
  if (m.flammability > 0.0f) return {"behavior", "batteries and sparks cannot burn"};
  if (m.conducts > 0.0f) return {"conducts", "batteries and sparks do not carry pulses"};
  return {};
}

bool UpdateBattery(StepContext& c, int x, int y) {
  // Every step: each conductor beside it takes a pulse as soon as it is ready, a steady current.
  // It counts as holding charge, so that every step looks for charge (Grid::charged): one that
  // did not would let a cell it sparks move without its charge in the same step.
  c.BeginCharge(x, y);
  c.charges += 1 + SparkFrom(c, x, y, c.At(x, y).material, false);
  c.Awake(x, y);
  return true;
}

bool UpdateSpark(StepContext& c, int x, int y) {
  c.BeginCharge(x, y);
  c.charges += SparkAround(c, x, y, c.At(x, y).material) + 1;
  c.Replace(x, y, Cell{});
  return true;
}

}  // namespace sandfall::detail

namespace sandfall {

Charge World::ChargeAt(int x, int y) const {
  const uint32_t v = impl_->grid.charge.origin[impl_->grid.Index(x, y)];
  if (v == 0) return Charge::kNone;
  // Its age as of the last step taken (0: sparked in it), not of the next.
  const int age = detail::ChargeAge(v, impl_->step) - 1;
  if (age >= detail::kReady) return Charge::kNone;
  return age < detail::kPulseLife ? Charge::kPulse : Charge::kResting;
}

int64_t World::Spark(int cx, int cy, const Brush& brush) {
  detail::Grid& g = impl_->grid;
  const detail::Tables& t = impl_->tables();
  const int r = std::clamp(brush.radius, 0, kMaxWorldSide);
  // A dab that misses the world sparks nothing; one that meets it is near enough for ints.
  if (int64_t{cx} + r < 0 || int64_t{cx} - r >= g.w || int64_t{cy} + r < 0 ||
      int64_t{cy} - r >= g.h)
    return 0;
  int64_t sparked = 0;
  for (int y = std::max(0, cy - r); y <= std::min(g.h - 1, cy + r); ++y) {
    for (int x = std::max(0, cx - r); x <= std::min(g.w - 1, cx + r); ++x) {
      const int dx = x - cx, dy = y - cy;
      if (!brush.square && dx * dx + dy * dy > r * r) continue;
      const detail::Props& p = t.props[g.At(x, y).material];
      uint32_t& v = g.charge.origin[g.Index(x, y)];
      if (p.conducts == detail::kNever || !detail::ChargeReady(v, impl_->step)) continue;
      // As if sparked on the step before the next, so that the next step passes it on.
      v = detail::Sparked(impl_->step - 1);
      ++sparked;
    }
  }
  if (sparked > 0) impl_->MarkOutside(cx - r, cy - r, cx + r, cy + r);
  return sparked;
}

}  // namespace sandfall
