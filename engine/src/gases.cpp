// Gases (smoke, steam): rise by buoyancy with a random sideways flicker, drift sideways when
// they cannot rise, and turn into their decay product at the end of their life.
#include "motion.h"
#include "rules.h"
#include "step.h"

namespace sandfall::detail {

bool AgeAndExpire(StepContext& c, int x, int y) {
  Cell& self = c.At(x, y);
  const Props& p = c.PropsOf(self);
  if (p.life_max == 0) return false;
  c.Awake(x, y);
  if (!c.rng.Roll(p.life_tick)) return false;
  if (self.timer > 1) {
    --self.timer;
    return false;
  }
  const int into = c.rng.Roll(p.decay_yield) ? p.decays_into : 0;
  c.Become(x, y, into);
  return true;
}

bool Buoyant(StepContext& c, int x, int y) {
  Cell& self = c.At(x, y);
  bool held = false;
  const int dx = c.rng.Range(-1, 1);
  for (int dy : {-1, 1}) {
    const Cell& target = c.At(x + dx, y + dy);
    const Chance chance = dy < 0 ? c.tables.Rise(self.material, target.material)
                                 : c.tables.Sink(self.material, target.material);
    const bool blocked =
        chance == kNever || (dx != 0 && c.PropsAt(x + dx, y).kind == Kind::kStatic &&
                             c.PropsAt(x, y + dy).kind == Kind::kStatic);
    if (blocked) {
      // A flicker into a blocked diagonal: another step's draw may go straight, if that is
      // open, so the particle stays awake (asleep, it would wait beside a wall for ever).
      if (dx != 0) {
        const uint8_t straight = c.At(x, y + dy).material;
        held = held || (dy < 0 ? c.tables.Rise(self.material, straight)
                               : c.tables.Sink(self.material, straight)) != kNever;
      }
      continue;
    }
    if (!c.rng.Roll(chance)) {
      held = true;
      continue;
    }
    c.Swap(x, y, x + dx, y + dy);
    return true;
  }
  if (held) c.Awake(x, y);
  return false;
}

void UpdateGas(StepContext& c, int x, int y) {
  if (AgeAndExpire(c, x, y)) return;
  c.HotGasPressure(x, y, c.PropsAt(x, y));
  if (Buoyant(c, x, y)) return;
  // Drift sideways into free cells.
  const Props& p = c.PropsAt(x, y);
  if (p.dispersion == 0) return;
  const int dx = c.rng.Bit() ? 1 : -1;
  const int want = c.rng.Range(1, p.dispersion);
  int k = 0;
  while (k < want && c.At(x + dx * (k + 1), y).material == 0) ++k;
  if (k > 0)
    c.Swap(x, y, x + dx * k, y);
  else if (c.At(x - dx, y).material == 0)
    c.Awake(x, y);
}

}  // namespace sandfall::detail
