// Listener: one pass over the cells in view with a per-material table of what each counts as.
#include "listen.h"

#include <algorithm>
#include <cmath>

namespace sandfall::app {
namespace {

enum : uint8_t { kLiquid = 1, kFire = 2, kExplosive = 4 };

// A liquid that fell in the last few steps is flowing; one falling at least this fast (quarter
// cells a step) is about to splash where it lands.
constexpr int kFlowingSteps = 8;
constexpr int kSplashSpeed = 8;
// A neighbour this hot makes a liquid cooler than kSizzleBelow sizzle (lava is about 1000 C).
constexpr float kRedHot = 400.0f;
constexpr float kSizzleBelow = 150.0f;

/// Every how many cells, each way, a view is looked at to stay within `budget` cells.
int Stride(int x0, int y0, int x1, int y1, int64_t budget) {
  const int64_t area = int64_t{x1 - x0 + 1} * (y1 - y0 + 1);
  return std::max(1, static_cast<int>(std::ceil(
                         std::sqrt(static_cast<double>(area) / static_cast<double>(budget)))));
}

}  // namespace

void Listener::Tables(const World& world) {
  const MaterialTable& t = world.Materials();
  if (&t == table_) return;
  table_ = &t;
  flags_.assign(256, 0);
  for (int id = 0; id < t.Size(); ++id) {
    const MaterialDef& m = t.Def(id);
    uint8_t f = 0;
    if (m.kind == Kind::kLiquid) f |= kLiquid;
    if (m.kind == Kind::kFire) f |= kFire;
    if (m.behavior == "explode") f |= kExplosive;
    flags_[static_cast<size_t>(id)] = f;
  }
  explosive_ = -1;
}

bool Listener::Clip(const World& world, int& x0, int& y0, int& x1, int& y1) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0);
  x1 = std::min(x1, world.Width() - 1), y1 = std::min(y1, world.Height() - 1);
  return x1 >= x0 && y1 >= y0;
}

void Listener::Rebase(const World& world, int x0, int y0, int x1, int y1, uint64_t edits,
                      int64_t budget) {
  Tables(world);
  int64_t explosive = 0;
  if (Clip(world, x0, y0, x1, y1)) {
    const int step = Stride(x0, y0, x1, y1, budget);
    const CellView cells = world.Cells();
    for (int y = y0; y <= y1; y += step)
      for (int x = x0; x <= x1; x += step)
        explosive += (flags_[cells.At(x, y).material] & kExplosive) != 0;
    explosive *= int64_t{step} * step;
  }
  explosive_ = explosive;
  edits_ = edits;
  view_[0] = x0, view_[1] = y0, view_[2] = x1, view_[3] = y1;
}

audio::Scene Listener::Listen(const World& world, int x0, int y0, int x1, int y1, uint64_t edits,
                              int64_t budget) {
  Tables(world);
  audio::Scene scene;
  int64_t explosive = 0;
  if (Clip(world, x0, y0, x1, y1)) {
    const int step = Stride(x0, y0, x1, y1, budget);
    const CellView cells = world.Cells();
    const TemperatureView heat = world.Temperatures();
    auto hot = [&](int x, int y) {
      if (!world.Inside(x, y)) return false;
      const Cell& n = cells.At(x, y);
      return (flags_[n.material] & kFire) != 0 || n.Burning() || heat.At(x, y) >= kRedHot;
    };
    int64_t burning = 0, flowing = 0, splashing = 0, sizzling = 0;
    for (int y = y0; y <= y1; y += step) {
      const Cell* row = &cells.At(0, y);
      for (int x = x0; x <= x1; x += step) {
        const Cell& c = row[x];
        const uint8_t f = flags_[c.material];
        if ((f & kFire) != 0 || c.Burning()) ++burning;
        if ((f & kExplosive) != 0) ++explosive;
        if ((f & kLiquid) == 0) continue;
        if (c.timer < kFlowingSteps) ++flowing;
        if (c.Speed() >= kSplashSpeed) ++splashing;
        if (heat.At(x, y) < kSizzleBelow &&
            (hot(x - 1, y) || hot(x + 1, y) || hot(x, y - 1) || hot(x, y + 1)))
          ++sizzling;
      }
    }
    const double n = static_cast<double>(step) * step;
    scene.burning = static_cast<double>(burning) * n;
    scene.flowing = static_cast<double>(flowing) * n;
    scene.splashing = static_cast<double>(splashing) * n;
    scene.sizzling = static_cast<double>(sizzling) * n;
    explosive *= int64_t{step} * step;
  }
  const bool same = explosive_ >= 0 && edits == edits_ && view_[0] == x0 && view_[1] == y0 &&
                    view_[2] == x1 && view_[3] == y1;
  blast_ = same && explosive < explosive_ ? static_cast<double>(explosive_ - explosive) : 0.0;
  explosive_ = explosive;
  edits_ = edits;
  view_[0] = x0, view_[1] = y0, view_[2] = x1, view_[3] = y1;
  return scene;
}

}  // namespace sandfall::app
