// Named behaviours that data cannot express (registered in behaviors.h): sources that pour out
// what touched them first, and drains that swallow what touches them.
#include "motion.h"
#include "rules.h"
#include "step.h"

namespace sandfall::detail {
namespace {

// Below first, so a source pours downwards when it can.
constexpr int kAround[4][2] = {{0, 1}, {-1, 0}, {1, 0}, {0, -1}};

bool Pourable(const Props& p) {
  return p.kind == Kind::kPowder || p.kind == Kind::kLiquid || p.kind == Kind::kGas ||
         p.kind == Kind::kFire;
}

}  // namespace

BehaviorProblem CheckPourer(const MaterialDef& m) {
  if (m.kind != Kind::kStatic) return {"behavior", "sources and drains must be static"};
  if (m.flammability > 0.0f) return {"behavior", "sources and drains cannot burn"};
  return {};
}

bool UpdateSource(StepContext& c, int x, int y) {
  Cell& self = c.At(x, y);
  if (self.timer == 0) {
    for (const auto& d : kAround) {
      const Cell& n = c.At(x + d[0], y + d[1]);
      if (n.material == 0 || !Pourable(c.PropsOf(n))) continue;
      self.timer = n.material;
      c.Awake(x, y);
      return true;
    }
    return true;
  }
  const Props& p = c.PropsOf(self);
  const uint8_t pours = self.timer;
  bool free = false;
  for (const auto& d : kAround) {
    const int nx = x + d[0], ny = y + d[1];
    if (c.At(nx, ny).material != 0) continue;
    free = true;
    if (c.rng.Roll(p.rate)) c.Spawn(nx, ny, pours);
  }
  if (free) c.Awake(x, y);
  return true;
}

bool UpdateDrain(StepContext& c, int x, int y) {
  for (const auto& d : kAround) {
    const int nx = x + d[0], ny = y + d[1];
    const Cell& n = c.At(nx, ny);
    if (n.material == 0 || !Pourable(c.PropsOf(n))) continue;
    c.Replace(nx, ny, Cell{});
  }
  return true;
}

}  // namespace sandfall::detail
