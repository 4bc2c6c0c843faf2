// World: storage, the step's order over stripes and chunks, painting, hashing and counts.
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <thread>

#include "step.h"
#include "thread_pool.h"

namespace sandfall {

using detail::Chunk;
using detail::Rect;
using detail::StepContext;

WorldDef DefaultWorldDef() {
  return WorldDef{};
}

struct World::Impl {
  WorldDef def;
  std::shared_ptr<const MaterialTable> materials;
  detail::Grid grid;
  uint64_t step = 0;
  uint64_t paints = 0;  // keys the random stream of painting
  std::unique_ptr<detail::ThreadPool> pool;
  std::vector<StepStats> stripe_stats;
  // By stripe, during a step: 0 while a stripe of the first pass is still to be updated.
  std::unique_ptr<std::atomic<uint8_t>[]> stripe_done;
  std::unique_ptr<std::atomic<uint8_t>[]> stripe_claimed;  // by place in the step's list
  std::vector<uint8_t> rightward;                          // this step's direction of each row
  StepStats stats;

  explicit Impl(const WorldDef& d) : def(d), materials(d.materials) {
    if (!materials) throw std::invalid_argument("WorldDef.materials is not set");
    if (d.width < 1 || d.height < 1 || d.width > kMaxWorldSide || d.height > kMaxWorldSide)
      throw std::invalid_argument("world size " + std::to_string(d.width) + "x" +
                                  std::to_string(d.height) + " is outside 1x1 .. 8192x8192");
    detail::Grid& g = grid;
    g.w = d.width, g.h = d.height;
    g.pad = kMaxReach + 2;
    g.stride = g.w + 2 * g.pad;
    Cell edge;
    edge.material = kEdge;
    g.storage.assign(static_cast<size_t>(g.stride) * static_cast<size_t>(g.h + 2 * g.pad), edge);
    g.origin = g.storage.data() + static_cast<size_t>(g.pad) * g.stride + g.pad;
    for (int y = 0; y < g.h; ++y) std::fill_n(&g.At(0, y), g.w, Cell{});
    g.heat.assign(g.storage.size(), 0.0f);
    g.temp = g.heat.data() + (g.origin - g.storage.data());
    for (int y = 0; y < g.h; ++y) std::fill_n(&g.T(0, y), g.w, AirTemperature());
    g.moved.assign(g.storage.size(), 0);
    g.moved0 = g.moved.data() + (g.origin - g.storage.data());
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
  }

  const detail::Tables& tables() const { return materials->tables(); }
  float AirTemperature() const { return tables().props[0].temperature; }

  /// Marks a box that changed from outside the step (painting), for the next step.
  void MarkOutside(int x0, int y0, int x1, int y1) {
    const int r = tables().reach;
    x0 = std::max(x0 - r, 0), y0 = std::max(y0 - r, 0);
    x1 = std::min(x1 + r, grid.w - 1), y1 = std::min(y1 + r, grid.h - 1);
    if (x0 > x1 || y0 > y1) return;
    for (int cy = y0 / kChunkSize; cy <= y1 / kChunkSize; ++cy) {
      for (int cx = x0 / kChunkSize; cx <= x1 / kChunkSize; ++cx) {
        Chunk& k = grid.ChunkAt(cx, cy);
        k.pending[step & 1][0].Add(std::max(x0, k.x0), std::max(y0, k.y0), std::min(x1, k.x1),
                                   std::min(y1, k.y1));
      }
    }
  }

  /// Updates the particle at (x, y), which is not empty and has not moved this step. (Not
  /// inlined, nor is UpdateMover: the row loop keeps its own state in registers around them.)
  [[gnu::noinline]] static void UpdateCell(StepContext& c, int x, int y) {
    const Cell& self = c.At(x, y);
    const detail::Props& p = c.P(self);
    if (p.kind == Kind::kStatic && !p.reactive && !self.Burning() &&
        p.behavior == detail::Behavior::kNone)
      return;
    c.Begin(x, y);
    switch (p.behavior) {
      case detail::Behavior::kExplode:
        if (self.Burning()) {
          detail::Explode(c, x, y);
          return;
        }
        break;
      case detail::Behavior::kSource:
        detail::UpdateSource(c, x, y);
        return;
      case detail::Behavior::kDrain:
        detail::UpdateDrain(c, x, y);
        return;
      case detail::Behavior::kNone:
        break;
    }
    if (self.Burning()) {
      if (detail::UpdateBurning(c, x, y)) return;
    } else if (p.reactive && p.kind != Kind::kFire) {
      if (detail::UpdateReactions(c, x, y)) return;
    }
    switch (p.kind) {
      case Kind::kPowder:
        detail::UpdatePowder(c, x, y);
        break;
      case Kind::kLiquid:
        detail::UpdateLiquid(c, x, y);
        break;
      case Kind::kGas:
        detail::UpdateGas(c, x, y);
        break;
      case Kind::kFire:
        detail::UpdateFire(c, x, y);
        break;
      default:
        break;
    }
  }

  /// UpdateCell for a particle of a mover material (Tables::mover) that is not burning: its
  /// kind's motion is all there is to do.
  [[gnu::noinline]] static void UpdateMover(StepContext& c, int x, int y, Kind kind) {
    c.Begin(x, y);
    if (kind == Kind::kPowder)
      detail::UpdatePowder(c, x, y);
    else
      detail::UpdateLiquid(c, x, y);
  }

  /// The update of a plain mover at `p` = (x, y) that can neither fall, sink nor slide
  /// (Grounded), where it is simple enough to do here; returns false, having changed nothing,
  /// where it is not. A liquid with no cure time that is boxed in on both sides only stops
  /// wandering (UpdateLiquid, Spread), and a rough grain of a powder with no at-rest reactions
  /// only stops (UpdatePowder): neither draws a random number.
  [[gnu::always_inline]] static bool QuietRest(StepContext& c, Cell* p, int x, int y, Kind mover) {
    const detail::Props& props = c.t.props[p->material];
    if (mover == Kind::kLiquid) {
      if (props.cure_time != 0) return false;
      if (props.dispersion != 0 &&
          !(c.t.stops_spread[p[-1].material] & c.t.stops_spread[p[1].material]))
        return false;
    } else if (detail::RoundGrain(*p, props) || !c.t.at_rest[p->material].empty() ||
               p->Speed() != 0) {
      return false;  // it may slip, soak, or roll on with the speed it landed with
    }
    if (p->Speed() != 0) {
      p->SetSpeed(0);
      c.Awake(x, y);
    }
    if (mover == Kind::kLiquid && p->timer < props.settle_time) {
      p->timer = props.settle_time;
      c.Awake(x, y);
    }
    return true;
  }

  /// Updates stripe `j`: the columns from j * kStripeWidth - offset, kStripeWidth of them,
  /// one band (the stripe's part of a chunk row) at a time, bottom band first.
  void UpdateStripe(int j, int offset, uint64_t step_key) {
    const int lo = std::max(0, j * detail::kStripeWidth - offset);
    const int hi = std::min(grid.w - 1, (j + 1) * detail::kStripeWidth - offset - 1);
    const int slot = (j >> 1) & 1;
    StepContext c(grid, tables(), step, step_key, slot, lo, hi);
    // Counted here and stored once: the stripes' counters share cache lines.
    StepStats st;
    const int here = static_cast<int>(step & 1);
    const int c0 = lo / kChunkSize, c1 = hi / kChunkSize;
    for (int cy = grid.ch - 1; cy >= 0; --cy) {
      // The band's part of its chunks' marks. They are not used up: another stripe may take
      // its own part of the same chunks later in the step.
      c.band = Rect{lo, cy * kChunkSize, hi, std::min(grid.h, (cy + 1) * kChunkSize) - 1};
      c.work = c.changed = c.awake = Rect{};
      if (def.sleep) {
        for (int cx = c0; cx <= c1; ++cx)
          for (const Rect& p : grid.ChunkAt(cx, cy).pending[here]) c.work.Add(p);
        c.work.x0 = std::max(c.work.x0, lo), c.work.x1 = std::min(c.work.x1, hi);
      } else {
        c.work = c.band;
      }
      if (c.work.Empty()) continue;
      UpdateBand(c, st);
      c.FinishBand();
      for (int cx = c0; cx <= c1; ++cx) {
        Chunk& k = grid.ChunkAt(cx, cy);
        if (c.work.x0 <= k.x1 && c.work.x1 >= k.x0) {
          k.updated = true;
          ++st.chunks_awake;
        }
      }
    }
    c.band = Rect{};
    stripe_stats[static_cast<size_t>(j)] = st;
  }

  /// Updates the band's cells: the bottom row first, each row in its direction for this step.
  /// The bounds are read afresh: changes widen them. Leaves c.work at what was updated.
  void UpdateBand(StepContext& c, StepStats& st) {
    for (int y = c.Bounds().y1; y >= c.Bounds().y0; --y) {
      const Rect b = c.Bounds();
      st.cells_visited += rightward[static_cast<size_t>(y)] ? UpdateRow<1>(c, y, b.x0, b.x1)
                                                            : UpdateRow<-1>(c, y, b.x0, b.x1);
    }
    HeatBand(c);
    c.work = c.Bounds();
  }

  /// Updates row y of the band from bx0 to bx1, or further as changes widen it, rightward
  /// (kDir 1) or leftward (-1); returns the cells visited. Most visited cells are empty and are
  /// skipped here, and the commonest updates of a plain powder or liquid are done here too, as
  /// its rule would do them, with the row's changes kept in registers (the rules' dispatch costs
  /// more than these updates): falling with nothing below, sinking into a lighter fluid below,
  /// and resting where it has nothing to do (QuietRest). Everything else goes to UpdateMover or
  /// UpdateCell.
  template <int kDir>
  int UpdateRow(StepContext& c, int y, int bx0, int bx1) {
    detail::Grid& g = grid;
    const detail::Tables& t = c.t;
    const std::ptrdiff_t stride = g.stride;
    Cell* const row = &g.At(0, y);
    float* const temp = &g.T(0, y);
    uint8_t* const moved = &g.moved0[g.I(0, y)];
    const int reach = c.Reach();
    const Rect band = c.band;
    // A fall from here reaches nothing outside the band.
    const bool inner_row = y - reach >= band.y0;
    const int inner_x0 = band.x0 + reach, inner_x1 = band.x1 - reach;
    Rect changed = c.changed;
    // The particle of material `m` at `p` = (x, y) went down `k` cells: the change, and the wake
    // of a liquid that fell (its timer goes back to 0, and its kind around the gap wanders).
    // Inlined by force: left to the compiler, `mix` took 4 % longer.
    auto went_down = [&](Cell * p, int x, int k, uint8_t m, Kind mover)
        __attribute__((always_inline)) {
      changed.Add(x, y, x, y + k);
      if (!inner_row || x < inner_x0 || x > inner_x1) c.MarkBeyondBand(x, y, x, y + k);
      if (mover == Kind::kLiquid) {
        p[k * stride].timer = 0;
        detail::WakeAround(c, p, m, 1);
      }
    };
    auto row_end = [&] { return detail::RowEnd(kDir, kDir > 0 ? bx1 : bx0, changed, band, reach); };
    int x = kDir > 0 ? bx0 : bx1;
    for (int end = row_end(); kDir > 0 ? x <= end : x >= end; x += kDir) {
      Cell* const p = row + x;
      const uint8_t m = p->material;
      if (m == 0 || moved[x] != 0) continue;
      const Kind mover = t.mover[m];
      // (A powder's timer is 0 but for a grain in flight.)
      const bool plain =
          mover != Kind::kEmpty && !p->Burning() && (p->timer == 0 || mover == Kind::kLiquid);
      const uint8_t below = p[stride].material;
      const detail::Chance* sink = t.sink.data() + m * 256u;
      if (plain && below == 0) {
        const int k = detail::FallInto(p, temp + x, moved + x, stride, c.fall_distance[p->Speed()],
                                       t.props[m].terminal);
        went_down(p, x, k, m, mover);
      } else if (plain && sink[below] != detail::kNever) {
        // Sinking into the fluid below, as FallDown has it: one cell, with a chance.
        if (p->Speed() != 0) {
          p->SetSpeed(0);
          c.Awake(x, y);
        }
        c.Begin(x, y);
        if (detail::SinkInto(c.rng, sink[below], p, temp + x, moved + x, stride))
          went_down(p, x, 1, m, mover);
        else
          c.Awake(x, y);
      } else if (!plain ||
                 (sink[p[stride - 1].material] | sink[p[stride + 1].material]) != detail::kNever ||
                 !QuietRest(c, p, x, y, mover)) {
        c.changed = changed;
        if (plain)
          UpdateMover(c, x, y, mover);
        else
          UpdateCell(c, x, y);
        changed = c.changed;
      }
      end = row_end();
    }
    c.changed = changed;
    return kDir > 0 ? x - bx0 : bx1 - x;
  }

  /// Heat, after the band's particles have moved: every cell of the bounds, empty or not,
  /// bottom row first and left to right, widening with the changes as the motion does. Most
  /// cells have the temperature of their right and lower neighbours and nothing to do about
  /// it: they are passed over here, without a call, eight at a time where they can be.
  static constexpr int kBlock = 8;
  /// Whether the kBlock temperatures from `right` and from `lower` all have the bits of `here`.
  /// (Bits, not values: -0 and +0 differ, and such a block is then looked at cell by cell.)
  static bool EvenBlock(const float* right, const float* lower, float here) {
    using Lanes = uint32_t __attribute__((vector_size(16)));
    uint32_t bits;
    std::memcpy(&bits, &here, sizeof bits);
    const Lanes h = {bits, bits, bits, bits};
    Lanes a, b, d, e;
    std::memcpy(&a, right, sizeof a);
    std::memcpy(&b, right + 4, sizeof b);
    std::memcpy(&d, lower, sizeof d);
    std::memcpy(&e, lower + 4, sizeof e);
    const Lanes diff = (a ^ h) | (b ^ h) | (d ^ h) | (e ^ h);
    uint64_t halves[2];
    std::memcpy(halves, &diff, sizeof halves);
    return (halves[0] | halves[1]) == 0;
  }

  void HeatBand(StepContext& c) {
    const detail::Tables& t = tables();
    // Which materials have nothing to do at temperature `calm_at` (the test of a single cell
    // below), for the last temperature a block of cells had.
    std::array<uint8_t, 256> calm{};
    float calm_at = std::numeric_limits<float>::quiet_NaN();
    for (int y = c.Bounds().y1; y >= c.Bounds().y0; --y) {
      const Rect b = c.Bounds();
      const Cell* row = &grid.At(0, y);
      const float* temp = &grid.T(0, y);
      const float* below = &grid.T(0, y + 1);
      int end = c.RightEnd(b.x1);
      for (int x = b.x0; x <= end; ++x) {
        const float here = temp[x];
        if (x + kBlock - 1 <= end) {
          if (EvenBlock(temp + x + 1, below + x, here)) {
            if (!(here == calm_at)) {
              calm_at = here;
              for (int m = 0; m < t.count; ++m)
                calm[static_cast<size_t>(m)] = t.HeatCalm(static_cast<uint8_t>(m), here);
            }
            bool all_calm = true;
            for (int k = 0; k < kBlock; ++k) all_calm &= calm[row[x + k].material] != 0;
            if (all_calm) {
              x += kBlock - 1;
              continue;
            }
          }
        }
        if (here == temp[x + 1] && here == below[x] && t.HeatCalm(row[x].material, here)) continue;
        detail::UpdateHeat(c, x, y);
        end = c.RightEnd(b.x1);
      }
    }
  }

  void StepOnce() {
    const uint64_t step_key = detail::Mix64(def.seed ^ detail::Mix64(step + 0x5eedULL));
    // The direction of each row and which stripes go first are drawn anew each step: a fixed
    // alternation would meet events that repeat with the step's parity (particles falling in
    // lockstep do) always in the same order, and bias them to one side.
    rightward.resize(static_cast<size_t>(grid.h));
    for (int y = 0; y < grid.h; y += 64) {
      const uint64_t bits =
          detail::Mix64(step_key + static_cast<uint64_t>(y) * 0x9e3779b97f4a7c15ULL);
      for (int i = 0; i < 64 && y + i < grid.h; ++i)
        rightward[static_cast<size_t>(y + i)] = static_cast<uint8_t>((bits >> i) & 1);
    }
    const uint64_t draw = detail::Mix64(step_key ^ 0xf1e2d3c4b5a69788ULL);
    const int first = static_cast<int>(draw & 1);
    const int offset = static_cast<int>((draw >> 1) % detail::kStripeWidth);
    const int count = (grid.w + offset + detail::kStripeWidth - 1) / detail::kStripeWidth;
    // Only stripes with something marked take part, and in the second pass their neighbours
    // (which the first pass may mark): a sleeping world wakes no thread.
    const int here = static_cast<int>(step & 1);
    std::vector<int> marked(static_cast<size_t>(grid.cw), def.sleep ? 0 : 1);
    if (def.sleep)
      for (int cy = 0; cy < grid.ch; ++cy)
        for (int cx = 0; cx < grid.cw; ++cx) {
          const Chunk& k = grid.ChunkAt(cx, cy);
          if (!k.pending[here][0].Empty() || !k.pending[here][1].Empty())
            ++marked[static_cast<size_t>(cx)];
        }
    auto work_of = [&](int j) {
      const int lo = std::max(0, j * detail::kStripeWidth - offset) / kChunkSize;
      const int hi = std::min(grid.w - 1, (j + 1) * detail::kStripeWidth - offset - 1) / kChunkSize;
      int work = 0;
      for (int cx = lo; cx <= hi; ++cx) work += marked[static_cast<size_t>(cx)];
      return work;
    };
    // Both passes go to the threads as one run, each pass busiest first, so that no thread is
    // left with a big one at the end. A stripe of the second pass touches only the two of the
    // first beside it, and waits for those alone: it may start while the first pass is still
    // at work further along. (Stripes that do not touch can run in any order, or at once: it
    // never changes the result.)
    std::vector<std::pair<int, int>> stripes;  // (marked chunks, stripe)
    for (int j = first; j < count; j += 2)
      if (const int work = work_of(j); work > 0) stripes.emplace_back(work, j);
    std::sort(stripes.begin(), stripes.end(), std::greater<>());
    const size_t first_pass = stripes.size();
    for (size_t j = 0; j < static_cast<size_t>(count); ++j) stripe_done[j].store(1);
    for (const auto& [work, j] : stripes) stripe_done[static_cast<size_t>(j)].store(0);
    for (int j = first ^ 1; j < count; j += 2) {
      const int work = work_of(j);
      const bool beside = (j > 0 && stripe_done[static_cast<size_t>(j - 1)].load() == 0) ||
                          (j + 1 < count && stripe_done[static_cast<size_t>(j + 1)].load() == 0);
      if (work > 0 || beside) stripes.emplace_back(work, j);
    }
    std::sort(stripes.begin() + static_cast<std::ptrdiff_t>(first_pass), stripes.end(),
              std::greater<>());
    for (StepStats& st : stripe_stats) st = StepStats{};
    for (size_t i = 0; i < stripes.size(); ++i) stripe_claimed[i].store(0);
    std::atomic<size_t> next{0};
    auto ready = [&](int j) {
      return (j == 0 || stripe_done[static_cast<size_t>(j - 1)].load(std::memory_order_acquire)) &&
             (j + 1 == count ||
              stripe_done[static_cast<size_t>(j + 1)].load(std::memory_order_acquire));
    };
    // Each thread takes stripes of the first pass while there are any, then the busiest stripe
    // of the second whose neighbours are done. No more threads than stripes: a sleeping world
    // wakes none.
    pool->Run(std::min(pool->Size(), static_cast<int>(stripes.size())), [&](int) {
      for (size_t i = next.fetch_add(1); i < first_pass; i = next.fetch_add(1)) {
        const int j = stripes[i].second;
        UpdateStripe(j, offset, step_key);
        stripe_done[static_cast<size_t>(j)].store(1, std::memory_order_release);
      }
      for (;;) {
        bool left = false, ran = false;
        for (size_t i = first_pass; i < stripes.size() && !ran; ++i) {
          if (stripe_claimed[i].load() != 0) continue;
          left = true;
          const int j = stripes[i].second;
          if (ready(j) && stripe_claimed[i].exchange(1) == 0) {
            UpdateStripe(j, offset, step_key);
            ran = true;
          }
        }
        if (!left) return;
        if (!ran) std::this_thread::yield();
      }
    });
    stats = StepStats{};
    for (const StepStats& s : stripe_stats) {
      stats.chunks_awake += s.chunks_awake;
      stats.cells_visited += s.cells_visited;
    }
    if (stats.chunks_awake > 64) {
      pool->Run(grid.ch, [&](int cy) { EndStep(cy); });
    } else {
      for (int cy = 0; cy < grid.ch; ++cy) EndStep(cy);
    }
    ++step;
  }

  /// After both passes, for chunk row `cy`: forget who moved (every moved flag lies in a chunk
  /// that was updated or is marked), and drop this step's marks: whatever they still cover was
  /// marked for the next step too. Rows of the moved flags that need clearing are cleared whole.
  void EndStep(int cy) {
    const int here = static_cast<int>(step & 1);
    int b0 = grid.w, b1 = -1;
    for (int cx = 0; cx < grid.cw; ++cx) {
      Chunk& k = grid.ChunkAt(cx, cy);
      bool marked = false;
      for (const auto& parity : k.pending)
        for (const Rect& r : parity) marked = marked || !r.Empty();
      k.pending[here][0] = k.pending[here][1] = Rect{};
      if (!k.updated && !marked) continue;
      k.updated = false;
      b0 = std::min(b0, k.x0), b1 = std::max(b1, k.x1);
    }
    if (b1 < b0) return;
    const int y1 = std::min(grid.h, (cy + 1) * kChunkSize);
    for (int y = cy * kChunkSize; y < y1; ++y)
      std::memset(&grid.moved0[grid.I(b0, y)], 0, static_cast<size_t>(b1 - b0 + 1));
  }

  /// Paints `material` on the cells of the box where `inside` holds, as the brush allows.
  /// `row`, if given, narrows row y to the cells from..to: it must keep every cell where
  /// `inside` holds, and saves the time of testing the others.
  int64_t PaintWhere(int x0, int y0, int x1, int y1, int material, const Brush& brush,
                     const std::function<bool(int, int)>& inside,
                     const std::function<void(int, int&, int&)>& row = {});

  /// The random stream for cells made outside the step (painting, loading).
  Cell FreshOutside(int x, int y, int material, uint64_t salt) {
    StepContext c(grid, tables(), step, detail::Mix64(def.seed ^ detail::Mix64(salt)), 0, 0,
                  grid.w - 1);
    c.Begin(x, y);
    return c.Fresh(material);
  }
};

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
  return CellView{g.origin, g.w, g.h, g.stride};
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
  impl_->grid.T(x, y) = impl_->tables().props[static_cast<size_t>(material)].temperature;
  ++impl_->paints;
}

void World::SetCell(int x, int y, Cell cell) {
  if (!Inside(x, y) || cell.material >= Materials().Size()) return;
  impl_->grid.At(x, y) = cell;
  impl_->MarkOutside(x, y, x, y);
}

TemperatureView World::Temperatures() const {
  const detail::Grid& g = impl_->grid;
  return TemperatureView{g.temp, g.w, g.h, g.stride};
}

float World::Temperature(int x, int y) const {
  return impl_->grid.T(x, y);
}

void World::SetTemperature(int x, int y, float celsius) {
  if (!Inside(x, y) || std::isnan(celsius)) return;
  impl_->grid.T(x, y) = std::clamp(celsius, kMinTemperature, kMaxTemperature);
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
      float& t = g.T(x, y);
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
      g.T(x, y) =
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
    const float* temp = &g.T(0, y);
    for (int x = 0; x < g.w; ++x)
      sum += static_cast<double>(t.props[row[x].material].capacity) * temp[x];
  }
  return sum;
}

namespace {

/// The squared distance from (px, py) to the segment from (ax, ay) to (bx, by).
double SegmentDistance2(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = ax + t * dx - px, ey = ay + t * dy - py;
  return ex * ex + ey * ey;
}

/// Pulls the ends of a segment that reach beyond +-kFar (far beyond any world) in along it,
/// so that the painting's integer arithmetic cannot overflow. False if none of it is within.
bool PullIn(int& x0, int& y0, int& x1, int& y1) {
  constexpr double kFar = 1 << 20;
  auto far = [&](int v) { return std::abs(static_cast<double>(v)) > kFar; };
  if (!far(x0) && !far(y0) && !far(x1) && !far(y1)) return true;
  const double ax = x0, ay = y0, dx = static_cast<double>(x1) - ax,
               dy = static_cast<double>(y1) - ay;
  double t0 = 0.0, t1 = 1.0;
  // Liang-Barsky: the part of the segment inside each of the four half-planes.
  const double p[4] = {-dx, dx, -dy, dy}, q[4] = {ax + kFar, kFar - ax, ay + kFar, kFar - ay};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
  }
  if (t0 > t1) return false;
  x0 = static_cast<int>(std::lround(ax + t0 * dx));
  y0 = static_cast<int>(std::lround(ay + t0 * dy));
  x1 = static_cast<int>(std::lround(ax + t1 * dx));
  y1 = static_cast<int>(std::lround(ay + t1 * dy));
  return true;
}

}  // namespace

int64_t World::Impl::PaintWhere(int x0, int y0, int x1, int y1, int material, const Brush& brush,
                                const std::function<bool(int, int)>& inside,
                                const std::function<void(int, int&, int&)>& row) {
  if (material < 0 || material >= materials->Size()) return 0;
  x0 = std::max(x0, 0), y0 = std::max(y0, 0);
  x1 = std::min(x1, grid.w - 1), y1 = std::min(y1, grid.h - 1);
  const uint64_t salt = ++paints;
  const uint32_t keep = detail::ToChance(brush.density);
  int64_t changed = 0;
  int bx0 = grid.w, by0 = grid.h, bx1 = -1, by1 = -1;
  for (int y = y0; y <= y1; ++y) {
    int from = x0, to = x1;
    if (row) {
      row(y, from, to);
      from = std::max(from, x0), to = std::min(to, x1);
    }
    for (int x = from; x <= to; ++x) {
      Cell& cell = grid.At(x, y);
      if (cell.material == material) continue;
      if (brush.only_over >= 0 && cell.material != brush.only_over) continue;
      if (!inside(x, y)) continue;
      if (keep < detail::kAlways) {
        detail::CellRandom r;
        r.Reset(detail::Mix64(salt * 0x9e3779b97f4a7c15ULL + static_cast<uint64_t>(y) * 65537 + x));
        if (!r.Roll(keep)) continue;
      }
      cell = FreshOutside(x, y, material, salt);
      grid.T(x, y) = tables().props[static_cast<size_t>(material)].temperature;
      ++changed;
      bx0 = std::min(bx0, x), by0 = std::min(by0, y);
      bx1 = std::max(bx1, x), by1 = std::max(by1, y);
    }
  }
  if (changed > 0) MarkOutside(bx0, by0, bx1, by1);
  return changed;
}

int64_t World::Paint(int cx, int cy, int material, const Brush& brush) {
  return PaintLine(cx, cy, cx, cy, material, brush);
}

// A stroke costs time in proportion to the cells it covers: each row is narrowed to the cells
// the brush can reach in it (a little wider, never narrower), and each cell there is tested in
// O(1). The cells painted are exactly those of the test, whatever the narrowing.
int64_t World::PaintLine(int x0, int y0, int x1, int y1, int material, const Brush& brush) {
  const int r = std::clamp(brush.radius, 0, kMaxWorldSide);
  const double reach2 = static_cast<double>(r) * r + r;  // a round edge, not a diamond
  if (!PullIn(x0, y0, x1, y1)) return 0;
  const int64_t dx = int64_t{x1} - x0, dy = int64_t{y1} - y0;
  const int64_t steps = std::max(std::abs(dx), std::abs(dy));
  const bool along_x = std::abs(dx) >= std::abs(dy);
  // Point i (0..steps) of the line moves one cell a step along its longer axis, and by 0 or 1
  // cells along the other: so the points i in [a, b] pass through every cell of the shorter
  // axis between those of points a and b.
  auto point_x = [&](int64_t i) { return steps ? x0 + dx * i / steps : int64_t{x0}; };
  auto point_y = [&](int64_t i) { return steps ? y0 + dy * i / steps : int64_t{y0}; };
  auto inside = [&](int x, int y) {
    if (!brush.square) return SegmentDistance2(x, y, x0, y0, x1, y1) <= reach2;
    // A square swept along the line: within r of some point of it along both axes. The
    // points within r of (x, y) along the longer axis are those from a to b; along the other
    // axis they cover the cells from point a's to point b's.
    const int64_t mid = along_x ? (dx < 0 ? int64_t{x0} - x : int64_t{x} - x0)
                                : (dy < 0 ? int64_t{y0} - y : int64_t{y} - y0);
    const int64_t a = std::max<int64_t>(0, mid - r), b = std::min(steps, mid + r);
    if (a > b) return false;
    const int64_t pa = along_x ? point_y(a) : point_x(a), pb = along_x ? point_y(b) : point_x(b);
    const int64_t v = along_x ? y : x;
    return v + r >= std::min(pa, pb) && v - r <= std::max(pa, pb);
  };
  // The cells of row y the brush can reach, a cell wider each side than it needs to be.
  auto row = [&](int y, int& from, int& to) {
    if (dy == 0) return;  // a row of the box, which is as tight as it gets
    double lo, hi;
    if (!brush.square) {
      // Within reach of the segment, so within reach of its line: a slab across the row.
      const double reach = std::sqrt(reach2) * std::sqrt(static_cast<double>(dx * dx + dy * dy));
      const double c = static_cast<double>(dx) * (static_cast<double>(y) - y0);
      const double e0 = (c - reach) / static_cast<double>(dy),
                   e1 = (c + reach) / static_cast<double>(dy);
      lo = x0 + std::min(e0, e1);
      hi = x0 + std::max(e0, e1);
    } else if (!along_x) {
      // The points within r of the row, along the line's longer axis, and their reach.
      const int64_t mid = dy < 0 ? int64_t{y0} - y : int64_t{y} - y0;
      const int64_t a = std::max<int64_t>(0, mid - r), b = std::min(steps, mid + r);
      if (a > b) return void(to = from - 1);
      lo = static_cast<double>(std::min(point_x(a), point_x(b)) - r);
      hi = static_cast<double>(std::max(point_x(a), point_x(b)) + r);
    } else {
      // A point's y is within a cell of the line's, so the points whose y can be within r of
      // the row are within r + 1 of it along the line.
      const double near0 = (static_cast<double>(y) - y0 - r - 1) * steps / dy;
      const double near1 = (static_cast<double>(y) - y0 + r + 1) * steps / dy;
      const double a = std::max(0.0, std::floor(std::min(near0, near1)) - 1);
      const double b = std::min(static_cast<double>(steps), std::ceil(std::max(near0, near1)) + 1);
      if (a > b) return void(to = from - 1);
      const double xa = x0 + (dx < 0 ? -a : a), xb = x0 + (dx < 0 ? -b : b);
      lo = std::min(xa, xb) - r;
      hi = std::max(xa, xb) + r;
    }
    lo = std::floor(lo) - 1, hi = std::ceil(hi) + 1;
    if (lo > from) from = lo > to ? to + 1 : static_cast<int>(lo);
    if (hi < to) to = hi < from ? from - 1 : static_cast<int>(hi);
  };
  // The box, clipped to just beyond the world (and so back into an int).
  auto clip = [](int64_t v, int side) {
    return static_cast<int>(std::clamp<int64_t>(v, -1, int64_t{side}));
  };
  const int w = impl_->grid.w, h = impl_->grid.h;
  return impl_->PaintWhere(clip(int64_t{std::min(x0, x1)} - r, w),
                           clip(int64_t{std::min(y0, y1)} - r, h),
                           clip(int64_t{std::max(x0, x1)} + r, w),
                           clip(int64_t{std::max(y0, y1)} + r, h), material, brush, inside, row);
}

int64_t World::PaintRect(int x0, int y0, int x1, int y1, int material, const Brush& brush) {
  return impl_->PaintWhere(std::min(x0, x1), std::min(y0, y1), std::max(x0, x1), std::max(y0, y1),
                           material, brush, [](int, int) { return true; });
}

int64_t World::Fill(int x, int y, int material) {
  if (!Inside(x, y) || material < 0 || material >= Materials().Size()) return 0;
  const int from = At(x, y).material;
  if (from == material) return 0;
  const int w = Width();
  std::vector<uint8_t> seen(static_cast<size_t>(w) * Height(), 0);
  std::vector<std::pair<int, int>> todo{{x, y}};
  seen[static_cast<size_t>(y) * w + x] = 1;
  int bx0 = x, by0 = y, bx1 = x, by1 = y;
  while (!todo.empty()) {
    auto [px, py] = todo.back();
    todo.pop_back();
    const int d[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& s : d) {
      const int nx = px + s[0], ny = py + s[1];
      if (!Inside(nx, ny)) continue;
      uint8_t& v = seen[static_cast<size_t>(ny) * w + nx];
      if (v || At(nx, ny).material != from) continue;
      v = 1;
      todo.emplace_back(nx, ny);
      bx0 = std::min(bx0, nx), by0 = std::min(by0, ny);
      bx1 = std::max(bx1, nx), by1 = std::max(by1, ny);
    }
  }
  Brush all;
  all.radius = 0;
  return impl_->PaintWhere(bx0, by0, bx1, by1, material, all, [&](int cx, int cy) {
    return seen[static_cast<size_t>(cy) * w + cx] != 0;
  });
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

uint64_t World::Edits() const {
  return impl_->paints;
}

void World::Clear() {
  detail::Grid& g = impl_->grid;
  for (int y = 0; y < g.h; ++y) std::fill_n(&g.At(0, y), g.w, Cell{});
  for (int y = 0; y < g.h; ++y) std::fill_n(&g.T(0, y), g.w, impl_->AirTemperature());
  impl_->MarkOutside(0, 0, g.w - 1, g.h - 1);
}

uint64_t World::Hash() const {
  const detail::Grid& g = impl_->grid;
  uint64_t h = 0xcbf29ce484222325ULL;
  auto mix = [&h](uint64_t v) { h = (h ^ v) * 0x100000001b3ULL; };
  mix(static_cast<uint64_t>(g.w));
  mix(static_cast<uint64_t>(g.h));
  for (int y = 0; y < g.h; ++y) {
    const Cell* row = &g.At(0, y);
    const float* temp = &g.T(0, y);
    for (int x = 0; x < g.w; ++x) {
      const Cell& c = row[x];
      uint32_t bits;
      std::memcpy(&bits, &temp[x], 4);
      mix(c.material | (c.shade << 8) | (c.timer << 16) | (static_cast<uint64_t>(c.state) << 24) |
          (static_cast<uint64_t>(bits) << 32));
    }
  }
  return detail::Mix64(h);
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
  return sizeof(Impl) + g.storage.capacity() * sizeof(Cell) + g.heat.capacity() * sizeof(float) +
         g.moved.capacity() + g.chunks.capacity() * sizeof(Chunk) + impl_->rightward.capacity() +
         impl_->stripe_stats.capacity() * (sizeof(StepStats) + 2);  // with stripe_done, _claimed
}

int64_t World::Particles() const {
  std::vector<int64_t> counts = Counts();
  return static_cast<int64_t>(Width()) * Height() - counts[0];
}

}  // namespace sandfall
