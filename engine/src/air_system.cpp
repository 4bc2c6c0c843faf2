// The air system (air_system.h). Its pass runs at the start of each step, on one thread: it reads
// the air's blocking and fans from the cells where they changed, steps the air, and lets its wind
// carry what is loose and its pressure break what is brittle.
//
// Everything here runs in a fixed order before the stripes, reading and writing the cells alone,
// so no thread count changes it; it visits only chunks whose air is moving or pressed (air.h
// keeps each chunk's strongest wind and pressure), whether the world's chunks sleep or not. With
// the air still everywhere it costs a look at each chunk's flag.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "air_system.h"

#include "flight.h"

namespace sandfall::detail {
namespace {

/// Below this wind (cells per step) in a whole chunk, nothing in it is carried: the chunk is not
/// visited.
constexpr float kStirWind = 0.05f;
/// Wind x drift (cells per step) at which a grain of powder on the surface is lifted into
/// flight; below it, powders lie still (a little sand drifts only in a strong wind).
constexpr float kLiftWind = 0.3f;
/// Wind x surface_wind (cells per step) over a liquid at which its top cells go with the wind.
constexpr float kSurfaceWind = 0.05f;
/// Furthest a particle is carried in one step, cells.
constexpr int kMaxCarry = 4;
/// The direction a fan was painted with, eighths of a turn clockwise from up (Cell::timer).
constexpr float kFanDirections[8][2] = {
    {0, -1}, {0.7071f, -0.7071f}, {1, 0},  {0.7071f, 0.7071f},
    {0, 1},  {-0.7071f, 0.7071f}, {-1, 0}, {-0.7071f, -0.7071f}};

/// Calls `f` with the index of each chunk of a box of world cells (inclusive, clipped to it).
template <typename F>
void ForChunks(const Grid& grid, int x0, int y0, int x1, int y1, F f) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0);
  x1 = std::min(x1, grid.w - 1), y1 = std::min(y1, grid.h - 1);
  for (int cy = y0 / kChunkSize; cy <= y1 / kChunkSize; ++cy)
    for (int cx = x0 / kChunkSize; cx <= x1 / kChunkSize; ++cx)
      f(static_cast<size_t>(cy * grid.cw + cx));
}

}  // namespace

BehaviorProblem CheckFan(const MaterialDef& m) {
  if (m.kind != Kind::kStatic) return {"behavior", "fans must be static"};
  if (m.fan_speed <= 0.0f) return {"fan_speed", "a fan needs a fan_speed above 0"};
  return {};
}

bool UpdateFan(StepContext&, int, int) {
  return true;  // it blows through the air pass, which reads it from the cells
}

void AirSystem::Resize(const Grid& grid) {
  field.Resize(grid.w, grid.h);
  dirty_ = std::make_unique<std::atomic<uint8_t>[]>(grid.chunks.size());
  stale_.assign(grid.chunks.size(), 1);
}

void AirSystem::Dirty(const Grid& grid, int x0, int y0, int x1, int y1) {
  ForChunks(grid, x0, y0, x1, y1, [&](size_t k) { dirty_[k].store(1, std::memory_order_relaxed); });
}

void AirSystem::Stale(const Grid& grid, int x0, int y0, int x1, int y1) {
  ForChunks(grid, x0, y0, x1, y1, [&](size_t k) { stale_[k] = 1; });
}

LayerView AirSystem::Layer(int f) const {
  return LayerView{Air::kFieldNames[f],
                   static_cast<int>(sizeof(float)),
                   kAirCell,
                   field.Width(),
                   field.Height(),
                   reinterpret_cast<const uint8_t*>(field.FieldOrigin(f)),
                   static_cast<std::ptrdiff_t>(field.Stride() * sizeof(float))};
}

uint64_t AirSystem::Hash(uint64_t h) const {
  if (field.Still()) return h;
  // A chunk may count as live with nothing in it (a gain too small to stay): equal air must hash
  // equal, and all of it still as none.
  const std::vector<float> state = field.State();
  if (std::all_of(state.begin(), state.end(), [](float v) { return v == 0.0f; })) return h;
  for (float v : state) {
    uint32_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    h = (h ^ bits) * 0x100000001b3ULL;
  }
  return h;
}

void AirSystem::Pass(Grid& grid, const Tables& t, uint64_t step, uint64_t seed, bool sleep,
                     const std::function<void(const Rect&)>& moved) {
  ReadCells(grid, t, step);
  field.Step(sleep);
  if (field.Still()) return;

  // What the air does to the particles, chunk by chunk, bottom row first.
  const uint64_t key = Mix64(seed ^ Mix64(step + 0xa1e5ULL));
  StepContext c(grid, t, step, key, 0, 0, grid.w - 1);
  for (int cy = grid.ch - 1; cy >= 0; --cy) {
    for (int cx = 0; cx < grid.cw; ++cx) {
      const bool windy = field.ChunkWind(cx, cy) >= kStirWind;
      const bool pressed = field.ChunkPressure(cx, cy) >= t.least_break;
      if (!windy && !pressed) continue;
      const Rect changed = ActOnChunk(grid, t, c, cx, cy, windy, pressed);
      // Moving or breaking a cell makes no charge: any there is was counted by the last step,
      // which then looks for it in this one.
      if (!changed.Empty()) moved(changed);
    }
  }
}

// The blocking and the fans, read from the cells of the chunks that changed: an air cell is
// blocked if any of its cells blocks and none is a fan (a fan beside a wall blows through it),
// or if all of them are liquid (a pool's air is water: the wind runs over its surface), and
// driven by the mean of its fans. Static cells change only where painted or turned into
// something else (Dirty); liquids move all the time, so a chunk whose cells moved is read
// again only when the air may reach it in this step.
void AirSystem::ReadCells(const Grid& grid, const Tables& t, uint64_t step) {
  const int here = static_cast<int>(step & 1);
  const bool active = field.Active();
  for (int cy = 0; cy < grid.ch; ++cy) {
    for (int cx = 0; cx < grid.cw; ++cx) {
      const size_t k = static_cast<size_t>(cy * grid.cw + cx);
      const Chunk& chunk = grid.chunks[k];
      const bool moved = !chunk.pending[here][0].Empty() || !chunk.pending[here][1].Empty();
      stale_[k] = static_cast<uint8_t>(stale_[k] | (moved ? 1 : 0));
      const bool dirty = dirty_[k].exchange(0) != 0;
      if (!dirty && !(active && stale_[k] != 0 && field.ActiveNear(cx, cy, 2))) continue;
      stale_[k] = 0;
      const int ax1 = std::min(field.Width(), (cx + 1) * kAirChunkSize);
      const int ay1 = std::min(field.Height(), (cy + 1) * kAirChunkSize);
      for (int ay = cy * kAirChunkSize; ay < ay1; ++ay)
        for (int ax = cx * kAirChunkSize; ax < ax1; ++ax) ReadAirCell(grid, t, ax, ay);
    }
  }
}

void AirSystem::ReadAirCell(const Grid& grid, const Tables& t, int ax, int ay) {
  // One look-up a cell for what the air reads of it; the fans, rare, in a second pass.
  const int x0 = ax * kAirCell, x1 = std::min(grid.w, (ax + 1) * kAirCell);
  const int y0 = ay * kAirCell, y1 = std::min(grid.h, (ay + 1) * kAirCell);
  uint8_t read = 0;
  int liquid = 0;
  for (int y = y0; y < y1; ++y) {
    const Cell* row = &grid.At(0, y);
    for (int x = x0; x < x1; ++x) {
      const uint8_t r = t.air_read[row[x].material];
      read |= r;
      liquid += r & Tables::kAirLiquid;
    }
  }
  const int cells = (x1 - x0) * (y1 - y0);
  float fx = 0.0f, fy = 0.0f;
  int fans = 0;
  if (read & Tables::kAirFan) {
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        const Cell& cell = grid.At(x, y);
        const Props& p = t.props[cell.material];
        if (p.air != AirRole::kFan) continue;
        const auto& d = kFanDirections[cell.timer & 7];
        fx += d[0] * p.fan_speed, fy += d[1] * p.fan_speed, ++fans;
      }
    }
  }
  const bool blocks = (read & Tables::kAirBlocks) != 0;
  const bool blocked = (blocks && fans == 0) || liquid == cells;
  if (blocked != field.Blocked(ax, ay)) field.SetBlocked(ax, ay, blocked);
  const float n = static_cast<float>(std::max(fans, 1));
  field.SetDrive(ax, ay, blocked ? 0.0f : fx / n, blocked ? 0.0f : fy / n);
}

namespace {

/// A liquid's top cell (open air above it) goes with the wind over it, a cell at a time: along
/// the surface into a free cell, or up onto the next cell of the surface, a crest the liquid
/// then spreads from; so a wind piles a pool up downwind.
void BlowSurface(Grid& grid, const Air& air, StepContext& c, const Props& p, int x, int y,
                 Rect& changed) {
  if (grid.At(x, y - 1).material != 0) return;
  const float push = air.WindX(x / kAirCell, (y - 1) / kAirCell) * p.surface_wind;
  if (std::abs(push) < kSurfaceWind) return;
  c.Begin(x, y);
  if (c.rng.Bits16() >= static_cast<uint32_t>(std::min(std::abs(push), 1.0f) * 65535.0f)) return;
  const int dx = push > 0.0f ? 1 : -1;
  int ny = y;
  if (grid.At(x + dx, y).material != 0) {
    if (grid.At(x + dx, y - 1).material != 0 ||
        c.tables.props[grid.At(x + dx, y).material].kind != Kind::kLiquid)
      return;
    ny = y - 1;
  }
  Cell& self = grid.At(x, y);
  self.state =
      static_cast<uint8_t>(dx > 0 ? self.state | Cell::kRight : self.state & ~Cell::kRight);
  if (!self.Burning()) self.timer = 0;  // it wanders on the way it was blown
  grid.Ref(x, y).SwapWith(grid.Index(x + dx, ny) - grid.Index(x, y));
  changed.Add(std::min(x, x + dx), ny, std::max(x, x + dx), y);
}

/// A grain with open air downwind (or above) is lifted into flight along the wind (wx, wy). It
/// leaves the ground rising, at up to the wind's speed (grains hop off a windswept surface): a
/// cloud, not a sheet along the ground.
void LiftGrain(Grid& grid, StepContext& c, int x, int y, float wx, float wy, Rect& changed) {
  const int dx = wx > 0.0f ? 1 : -1;
  if (grid.At(x + dx, y).material != 0 && grid.At(x, y - 1).material != 0) return;
  c.Begin(x, y);
  const int vx = static_cast<int>(std::lround(wx * 4.0f));
  const int hop =
      static_cast<int>((c.rng.Bits16() * static_cast<uint32_t>(std::abs(vx) + 1)) >> 16);
  Launch(grid.At(x, y), vx, static_cast<int>(std::lround(wy * 4.0f)) - 1 - hop);
  changed.Add(x, y, x, y);
}

/// A gas or a flame goes with the wind (wx, wy), cell by cell into free cells: a share of a cell
/// per step as the wind blows, along each axis by its share of the wind.
void CarryGas(Grid& grid, StepContext& c, int x, int y, float wx, float wy, Rect& changed) {
  const float speed = std::abs(wx) + std::abs(wy);
  c.Begin(x, y);
  int go = std::min(kMaxCarry, static_cast<int>(speed));
  if (c.rng.Bits16() < static_cast<uint32_t>((speed - std::floor(speed)) * 65536.0f)) ++go;
  int px = x, py = y;
  for (int i = 0; i < go; ++i) {
    const bool along_x = c.rng.Bits16() < static_cast<uint32_t>(std::abs(wx) / speed * 65536.0f);
    const int nx = px + (along_x ? (wx > 0.0f ? 1 : -1) : 0);
    const int ny = py + (along_x ? 0 : (wy > 0.0f ? 1 : -1));
    if (grid.At(nx, ny).material != 0) break;
    // Every plane goes with it; both cells count as moved.
    grid.Ref(px, py).SwapWith(grid.Index(nx, ny) - grid.Index(px, py));
    changed.Add(std::min(px, nx), std::min(py, ny), std::max(px, nx), std::max(py, ny));
    px = nx, py = ny;
  }
}

}  // namespace

Rect AirSystem::ActOnChunk(Grid& grid, const Tables& t, StepContext& c, int cx, int cy, bool windy,
                           bool pressed) {
  const Chunk& k = grid.ChunkAt(cx, cy);
  Rect changed, broken;
  for (int y = k.y1; y >= k.y0; --y) {
    for (int x = k.x0; x <= k.x1; ++x) {
      const Cell& cell = grid.At(x, y);
      const Props& p = t.props[cell.material];
      const int ax = x / kAirCell, ay = y / kAirCell;
      if (pressed && p.breaks_above < kNoPressure &&
          field.PressureAround(ax, ay) >= p.breaks_above) {
        // Pressed past what it takes: it breaks, keeping its temperature.
        c.Begin(x, y);
        grid.At(x, y) = c.Fresh(p.breaks_into);
        if (t.props[p.breaks_into].makes_charge) grid.charged = true;
        grid.moved.origin[grid.Index(x, y)] = 1;
        changed.Add(x, y, x, y);
        broken.Add(x, y, x, y);
        continue;
      }
      if (!windy || grid.moved.origin[grid.Index(x, y)] != 0) continue;
      if (p.surface_wind != 0.0f) {
        BlowSurface(grid, field, c, p, x, y, changed);
        continue;
      }
      if (p.drift == 0.0f) continue;
      const float wx = field.WindX(ax, ay) * p.drift, wy = field.WindY(ax, ay) * p.drift;
      if (p.kind == Kind::kPowder) {
        if (std::abs(wx) + std::abs(wy) >= kLiftWind && !cell.Burning() && !Flying(cell))
          LiftGrain(grid, c, x, y, wx, wy, changed);
      } else if (p.kind == Kind::kGas || p.kind == Kind::kFire) {
        CarryGas(grid, c, x, y, wx, wy, changed);
      }
    }
  }
  // What broke blocks the air differently; the whole box the chunk changed is read again.
  if (!broken.Empty()) Dirty(grid, changed.x0, changed.y0, changed.x1, changed.y1);
  return changed;
}

}  // namespace sandfall::detail
