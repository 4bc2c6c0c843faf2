// World: storage (the grid, its planes and chunks), the public accessors, hashing and counts.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <thread>

#include "world_impl.h"

namespace sandfall {

using detail::Chunk;
using detail::Rect;

WorldDef DefaultWorldDef() {
  return WorldDef{};
}

World::Impl::Impl(const WorldDef& d) : def(d), materials(d.materials) {
  if (!materials) throw std::invalid_argument("WorldDef.materials is not set");
  if (d.width < 1 || d.height < 1 || d.width > kMaxWorldSide || d.height > kMaxWorldSide)
    throw std::invalid_argument("world size " + std::to_string(d.width) + "x" +
                                std::to_string(d.height) + " is outside 1x1 .. 8192x8192");
  detail::Grid& g = grid;
  g.w = d.width, g.h = d.height;
  g.pad = kMaxReach + 2;
  g.stride = g.w + 2 * g.pad;
  const size_t size = static_cast<size_t>(g.stride) * static_cast<size_t>(g.h + 2 * g.pad);
  const std::ptrdiff_t origin = g.Index(g.pad, g.pad);
  Cell edge;
  edge.material = kEdge;
  g.cells.Make(size, origin, edge);
#define SANDFALL_PLANE_MAKE(Plane, member) g.member.Make(size, origin, Plane::kBorder);
  SANDFALL_PLANES(SANDFALL_PLANE_MAKE)
#undef SANDFALL_PLANE_MAKE
  g.moved.Make(size, origin, 0);
  for (int y = 0; y < g.h; ++y)
    for (int x = 0; x < g.w; ++x) Empty(g.Index(x, y));
  g.cw = (g.w + kChunkSize - 1) / kChunkSize;
  g.ch = (g.h + kChunkSize - 1) / kChunkSize;
  g.chunks.resize(static_cast<size_t>(g.cw) * g.ch);
  for (int cy = 0; cy < g.ch; ++cy) {
    for (int cx = 0; cx < g.cw; ++cx) {
      Chunk& k = g.ChunkAt(cx, cy);
      k.x0 = cx * kChunkSize, k.y0 = cy * kChunkSize;
      k.x1 = std::min(g.w, k.x0 + kChunkSize) - 1;
      k.y1 = std::min(g.h, k.y0 + kChunkSize) - 1;
    }
  }
  int threads = d.threads > 0 ? d.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::clamp(threads, 1, 64);
  pool = std::make_unique<detail::ThreadPool>(threads);
  stripe_stats.resize(static_cast<size_t>(g.w / detail::kStripeWidth + 2));
  stripe_done = std::make_unique<std::atomic<uint8_t>[]>(stripe_stats.size());
  stripe_claimed = std::make_unique<std::atomic<uint8_t>[]>(stripe_stats.size());
  air.Resize(g);
  bodies.Resize(stripe_stats.size());
}

/// Marks a box that changed from outside the step (painting), for the next step.
void World::Impl::MarkOutside(int x0, int y0, int x1, int y1, bool air_too, bool and_next) {
  if (air_too) air.Dirty(grid, x0, y0, x1, y1);
  grid.charged = true;  // what changed may hold charge, or make it: the next step looks
  MarkCells(x0, y0, x1, y1, and_next);
}

void World::Impl::MarkCells(int x0, int y0, int x1, int y1, bool and_next) {
  const int r = tables().reach;
  x0 = std::max(x0 - r, 0), y0 = std::max(y0 - r, 0);
  x1 = std::min(x1 + r, grid.w - 1), y1 = std::min(y1 + r, grid.h - 1);
  if (x0 > x1 || y0 > y1) return;
  for (int cy = y0 / kChunkSize; cy <= y1 / kChunkSize; ++cy) {
    for (int cx = x0 / kChunkSize; cx <= x1 / kChunkSize; ++cx) {
      Chunk& k = grid.ChunkAt(cx, cy);
      for (uint64_t s = step; s <= step + (and_next ? 1 : 0); ++s)
        k.pending[s & 1][0].Add(std::max(x0, k.x0), std::max(y0, k.y0), std::min(x1, k.x1),
                                std::min(y1, k.y1));
    }
  }
}

World::World(const WorldDef& def) : impl_(std::make_unique<Impl>(def)) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

int World::Width() const {
  return impl_->grid.w;
}
int World::Height() const {
  return impl_->grid.h;
}
uint64_t World::Seed() const {
  return impl_->def.seed;
}
int World::Threads() const {
  return impl_->pool->Size();
}

void World::RunOnThreads(int count, const std::function<void(int)>& task) const {
  if (count > 0) impl_->pool->Run(count, task);
}

uint64_t World::StepCount() const {
  return impl_->step;
}
const MaterialTable& World::Materials() const {
  return *impl_->materials;
}
const std::shared_ptr<const MaterialTable>& World::MaterialsPtr() const {
  return impl_->materials;
}
const StepStats& World::LastStepStats() const {
  return impl_->stats;
}

void World::Step() {
  impl_->StepOnce();
}
void World::Step(int steps) {
  for (int i = 0; i < steps; ++i) impl_->StepOnce();
}

CellView World::Cells() const {
  const detail::Grid& g = impl_->grid;
  return CellView{g.cells.origin, g.w, g.h, g.stride};
}

bool World::Inside(int x, int y) const {
  return x >= 0 && y >= 0 && x < impl_->grid.w && y < impl_->grid.h;
}

const Cell& World::At(int x, int y) const {
  return impl_->grid.At(x, y);
}

void World::Set(int x, int y, int material) {
  if (!Inside(x, y) || material < 0 || material >= Materials().Size()) return;
  // Keyed by position and a counter of edits, so the same edits give the same cells.
  SetCell(x, y, impl_->FreshOutside(x, y, material, ~impl_->paints));
  impl_->FreshPlanes(impl_->grid.Index(x, y), static_cast<uint8_t>(material));
  ++impl_->paints;
}

void World::SetCell(int x, int y, Cell cell) {
  if (!Inside(x, y) || cell.material >= Materials().Size()) return;
  impl_->NoteLost(x, y, cell.material);
  impl_->grid.At(x, y) = cell;
  impl_->MarkOutside(x, y, x, y);
}

TemperatureView World::Temperatures() const {
  const detail::Grid& g = impl_->grid;
  return TemperatureView{g.temperature.origin, g.w, g.h, g.stride};
}

float World::Temperature(int x, int y) const {
  return impl_->grid.Temperature(x, y);
}

float World::SensedTemperature(int x, int y) const {
  return impl_->tables().Sensed(impl_->grid.At(x, y).material, impl_->grid.Temperature(x, y));
}

void World::SetTemperature(int x, int y, float celsius) {
  if (!Inside(x, y) || std::isnan(celsius)) return;
  impl_->grid.Temperature(x, y) = std::clamp(celsius, kMinTemperature, kMaxTemperature);
  impl_->MarkOutside(x, y, x, y);
}

int64_t World::Heat(int cx, int cy, float degrees, const Brush& brush) {
  if (std::isnan(degrees) || degrees == 0.0f) return 0;
  detail::Grid& g = impl_->grid;
  const int r = std::clamp(brush.radius, 0, kMaxWorldSide);
  const int x0 = std::max(cx - r, 0), y0 = std::max(cy - r, 0);
  const int x1 = std::min(cx + r, g.w - 1), y1 = std::min(cy + r, g.h - 1);
  int64_t changed = 0;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const int dx = x - cx, dy = y - cy;
      if (!brush.square && dx * dx + dy * dy > r * r + r) continue;
      float& t = g.Temperature(x, y);
      const float to = std::clamp(t + degrees, kMinTemperature, kMaxTemperature);
      if (to == t) continue;
      t = to;
      ++changed;
    }
  if (changed > 0) impl_->MarkOutside(x0, y0, x1, y1);
  return changed;
}

void World::RestoreTemperatures(std::span<const float> celsius) {
  detail::Grid& g = impl_->grid;
  if (celsius.size() != static_cast<size_t>(g.w) * g.h)
    throw std::invalid_argument("a snapshot of " + std::to_string(celsius.size()) +
                                " temperatures does not fit a world of " + std::to_string(g.w) +
                                "x" + std::to_string(g.h));
  for (int y = 0; y < g.h; ++y)
    for (int x = 0; x < g.w; ++x) {
      const float t = celsius[static_cast<size_t>(y) * g.w + x];
      g.Temperature(x, y) =
          std::isnan(t) ? impl_->AirTemperature() : std::clamp(t, kMinTemperature, kMaxTemperature);
    }
  impl_->MarkOutside(0, 0, g.w - 1, g.h - 1);
}

double World::TotalHeat() const {
  const detail::Grid& g = impl_->grid;
  const detail::Tables& t = impl_->tables();
  double sum = 0.0;
  for (int y = 0; y < g.h; ++y) {
    const Cell* row = &g.At(0, y);
    const float* temp = &g.Temperature(0, y);
    for (int x = 0; x < g.w; ++x)
      sum += static_cast<double>(t.props[row[x].material].capacity) * temp[x];
  }
  return sum;
}

void World::Restore(std::span<const Cell> cells) {
  detail::Grid& g = impl_->grid;
  if (cells.size() != static_cast<size_t>(g.w) * g.h)
    throw std::invalid_argument("a snapshot of " + std::to_string(cells.size()) +
                                " cells does not fit a world of " + std::to_string(g.w) + "x" +
                                std::to_string(g.h));
  for (const Cell& c : cells)
    if (c.material >= Materials().Size())
      throw std::invalid_argument("a snapshot holds unknown material " +
                                  std::to_string(c.material));
  impl_->bodies.Forget();
  for (int y = 0; y < g.h; ++y)
    std::copy_n(cells.data() + static_cast<size_t>(y) * g.w, g.w, &g.At(0, y));
  impl_->MarkOutside(0, 0, g.w - 1, g.h - 1);
}

void World::Restore(std::span<const Cell> cells, uint64_t step, uint64_t edits) {
  Restore(cells);
  impl_->step = step;
  impl_->paints = edits;
  // Marks are kept by the parity of the step they are for: move them to the new one.
  for (Chunk& k : impl_->grid.chunks) {
    k.pending[step & 1][0].Add(k.pending[(step & 1) ^ 1][0]);
    k.pending[step & 1][0].Add(k.pending[(step & 1) ^ 1][1]);
  }
}

std::vector<BodyInfo> World::Bodies() const {
  return impl_->bodies.List();
}

void World::RestoreBodies(std::span<const BodyInfo> bodies) {
  if (!impl_->def.bodies) {
    impl_->bodies.Forget();
    return;
  }
  impl_->bodies.Restore(bodies, impl_->BodiesHostMaker());
}

uint64_t World::Edits() const {
  return impl_->paints;
}

void World::Clear() {
  detail::Grid& g = impl_->grid;
  impl_->bodies.Forget();
  for (int y = 0; y < g.h; ++y)
    for (int x = 0; x < g.w; ++x) impl_->Empty(g.Index(x, y));
  impl_->MarkOutside(0, 0, g.w - 1, g.h - 1);
  impl_->air.field.Clear();
}

AirSample World::AirAt(int x, int y) const {
  const detail::Air& a = impl_->air.field;
  const int ax = std::clamp(x, 0, impl_->grid.w - 1) / kAirCell;
  const int ay = std::clamp(y, 0, impl_->grid.h - 1) / kAirCell;
  return AirSample{a.Pressure(ax, ay), a.WindX(ax, ay), a.WindY(ax, ay), a.Blocked(ax, ay)};
}

bool World::AirStill() const {
  return impl_->air.field.Still();
}

int World::Blow(int cx, int cy, float wind_x, float wind_y, int radius) {
  if (!std::isfinite(wind_x) || !std::isfinite(wind_y)) return 0;
  detail::Air& a = impl_->air.field;
  const int r = std::clamp(radius, 0, kMaxWorldSide) / kAirCell;
  const int acx = cx / kAirCell, acy = cy / kAirCell;
  int blown = 0;
  for (int ay = std::max(0, acy - r); ay <= std::min(a.Height() - 1, acy + r); ++ay)
    for (int ax = std::max(0, acx - r); ax <= std::min(a.Width() - 1, acx + r); ++ax) {
      const int dx = ax - acx, dy = ay - acy;
      if (dx * dx + dy * dy > r * r + r || a.Blocked(ax, ay)) continue;
      a.BlowUpTo(ax, ay, wind_x, wind_y);
      ++blown;
    }
  return blown;
}

std::vector<int64_t> World::Counts() const {
  std::vector<int64_t> counts(static_cast<size_t>(Materials().Size()), 0);
  const detail::Grid& g = impl_->grid;
  for (int y = 0; y < g.h; ++y) {
    const Cell* row = &g.At(0, y);
    for (int x = 0; x < g.w; ++x) ++counts[row[x].material];
  }
  return counts;
}

size_t World::MemoryBytes() const {
  const detail::Grid& g = impl_->grid;
  size_t planes = g.cells.storage.capacity() * sizeof(Cell) + g.moved.storage.capacity();
#define SANDFALL_PLANE_BYTES(Plane, member) \
  planes += g.member.storage.capacity() * sizeof(Plane::Value);
  SANDFALL_PLANES(SANDFALL_PLANE_BYTES)
#undef SANDFALL_PLANE_BYTES
  return sizeof(Impl) + planes + g.chunks.capacity() * sizeof(Chunk) + impl_->rightward.capacity() +
         impl_->stripe_stats.capacity() * (sizeof(StepStats) + 2);  // with stripe_done, _claimed
}

int64_t World::Particles() const {
  std::vector<int64_t> counts = Counts();
  return static_cast<int64_t>(Width()) * Height() - counts[0];
}

}  // namespace sandfall
