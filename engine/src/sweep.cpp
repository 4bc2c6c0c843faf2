// The sweep of one step over a stripe: its bands bottom first, each band's rows in their
// directions, with the commonest updates of plain powders and liquids done in the row loop, and
// then heat over the band.
#include <algorithm>
#include <array>
#include <cstring>
#include <limits>

#include "electricity.h"
#include "motion.h"
#include "rules.h"
#include "world_impl.h"

namespace sandfall {

using detail::Chunk;
using detail::Rect;
using detail::StepContext;

namespace {

/// Updates the particle at (x, y), which is not empty and has not moved this step. (Not
/// inlined, nor is UpdateMover: the row loop keeps its own state in registers around them.)
[[gnu::noinline]] void UpdateCell(StepContext& c, int x, int y) {
  const Cell& self = c.At(x, y);
  const detail::Props& p = c.PropsOf(self);
  if (p.kind == Kind::kStatic && !p.reactive && !self.Burning() &&
      p.behavior == detail::Behavior::kNone)
    return;
  c.Begin(x, y);
  if (p.behavior != detail::Behavior::kNone &&
      detail::RuleOf(p.behavior).update(c, x, y))  // the registry, behaviors.h
    return;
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
[[gnu::noinline]] void UpdateMover(StepContext& c, int x, int y, Kind kind) {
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
[[gnu::always_inline]] inline bool QuietRest(StepContext& c, Cell* p, int x, int y, Kind mover) {
  const detail::Props& props = c.tables.props[p->material];
  if (mover == Kind::kLiquid) {
    if (props.cure_time != 0) return false;
    if (props.dispersion != 0 && (c.tables.SpreadsInto(p->material, p[-1].material) ||
                                  c.tables.SpreadsInto(p->material, p[1].material)))
      return false;
  } else if (detail::RoundGrain(*p, props) || !c.tables.at_rest[p->material].empty() ||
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

}  // namespace

/// Updates stripe `j`: the columns from j * kStripeWidth - offset, kStripeWidth of them,
/// one band (the stripe's part of a chunk row) at a time, bottom band first.
void World::Impl::UpdateStripe(int j, int offset, uint64_t step_key) {
  const int lo = std::max(0, j * detail::kStripeWidth - offset);
  const int hi = std::min(grid.w - 1, (j + 1) * detail::kStripeWidth - offset - 1);
  const int slot = (j >> 1) & 1;
  StepContext c(grid, tables(), step, step_key, slot, lo, hi);
  c.air = &air.field;
  c.air_dirty = air.DirtyFlags();
  if (def.bodies) c.lost = bodies.LostIn(static_cast<size_t>(j));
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
  st.charges = c.charges;
  stripe_stats[static_cast<size_t>(j)] = st;
}

/// Updates the band's cells: the bottom row first, each row in its direction for this step.
/// The bounds are read afresh: changes widen them. Leaves c.work at what was updated.
void World::Impl::UpdateBand(StepContext& c, StepStats& st) {
  const bool fast = def.fast_paths;
  for (int y = c.Bounds().y1; y >= c.Bounds().y0; --y) {
    const Rect b = c.Bounds();
    const bool right = rightward[static_cast<size_t>(y)] != 0;
    if (fast && grid.charged)
      st.cells_visited +=
          right ? UpdateRow<1, true>(c, y, b.x0, b.x1) : UpdateRow<-1, true>(c, y, b.x0, b.x1);
    else if (fast)
      st.cells_visited +=
          right ? UpdateRow<1, false>(c, y, b.x0, b.x1) : UpdateRow<-1, false>(c, y, b.x0, b.x1);
    else
      st.cells_visited +=
          right ? UpdateRowByRule<1>(c, y, b.x0, b.x1) : UpdateRowByRule<-1>(c, y, b.x0, b.x1);
  }
  if (grid.charged) ChargeBand(c);
  if (fast)
    HeatBand<true>(c);
  else
    HeatBand<false>(c);
  c.work = c.Bounds();
}

/// Updates row y of the band from bx0 to bx1, or further as changes widen it, rightward
/// (kDir 1) or leftward (-1); returns the cells visited. Most visited cells are empty and are
/// skipped here, and the commonest updates of a plain powder or liquid are done here too, as
/// its rule would do them, with the row's changes kept in registers (the rules' dispatch costs
/// more than these updates): falling with nothing below, sinking into a lighter fluid below,
/// and resting where it has nothing to do (QuietRest). Everything else goes to UpdateMover or
/// UpdateCell. With kCharged false (Grid::charged), no cell holds charge and the moves here
/// carry none.
template <int kDir, bool kCharged>
int World::Impl::UpdateRow(StepContext& c, int y, int bx0, int bx1) {
  detail::Grid& g = grid;
  const detail::Tables& t = c.tables;
  const std::ptrdiff_t stride = g.stride;
  // The row in every plane but charge; a cell's own place in them is made only where it moves,
  // and its charge's, if any cell has some, is read from the grid there: one more pointer
  // held through the loop spilled, and cost every visited cell (`busy` 2 %).
  detail::CellRef row = g.Ref(0, y);
  row.charge = nullptr;
  auto here = [&](int x) __attribute__((always_inline)) {
    detail::CellRef r = row + x;
    if constexpr (kCharged) r.charge = g.charge.origin + (r.cell - g.cells.origin);
    return r;
  };
  Cell* const cells = row.cell;
  const uint8_t* const moved = row.moved;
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
    Cell* const p = cells + x;
    const uint8_t m = p->material;
    if (m == 0 || moved[x] != 0) continue;
    const Kind mover = t.mover[m];
    // (A powder's timer is 0 but for a grain in flight.)
    const bool plain =
        mover != Kind::kEmpty && !p->Burning() && (p->timer == 0 || mover == Kind::kLiquid);
    const uint8_t below = p[stride].material;
    const detail::Chance* sink = t.sink.data() + m * 256u;
    if (plain && below == 0) {
      const int k =
          detail::FallInto(here(x), stride, c.fall_distance[p->Speed()], t.props[m].terminal);
      went_down(p, x, k, m, mover);
    } else if (plain && sink[below] != detail::kNever) {
      // Sinking into the fluid below, as FallDown has it: one cell, with a chance.
      if (p->Speed() != 0) {
        p->SetSpeed(0);
        c.Awake(x, y);
      }
      c.Begin(x, y);
      if (detail::SinkInto(c.rng, sink[below], here(x), stride))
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

template <int kDir>
int World::Impl::UpdateRowByRule(StepContext& c, int y, int bx0, int bx1) {
  auto row_end = [&] {
    return detail::RowEnd(kDir, kDir > 0 ? bx1 : bx0, c.changed, c.band, c.Reach());
  };
  int x = kDir > 0 ? bx0 : bx1;
  for (int end = row_end(); kDir > 0 ? x <= end : x >= end; x += kDir) {
    if (c.At(x, y).material != 0 && !c.Moved(x, y)) UpdateCell(c, x, y);
    end = row_end();
  }
  return kDir > 0 ? x - bx0 : bx1 - x;
}

/// Charge, after the band's particles have moved: every charged cell of the bounds, which
/// keeps itself awake, ages and passes its pulse on. Cells it sparks are stamped with this
/// step, so the order they are met in changes nothing.
void World::Impl::ChargeBand(StepContext& c) {
  for (int y = c.Bounds().y1; y >= c.Bounds().y0; --y) {
    const Rect b = c.Bounds();
    const uint32_t* row = grid.charge.origin + grid.Index(0, y);
    int end = c.RightEnd(b.x1);
    for (int x = b.x0; x <= end; ++x) {
      if (row[x] == 0) continue;
      c.charges += detail::UpdateCharge(c, x, y);
      end = c.RightEnd(b.x1);
    }
  }
}

/// Heat, after the band's particles have moved: every cell of the bounds, empty or not,
/// bottom row first and left to right, widening with the changes as the motion does. Most
/// cells have the temperature of their right and lower neighbours and nothing to do about
/// it: they are passed over here, without a call, eight at a time where they can be.
constexpr int kBlock = 8;
/// Whether the kBlock temperatures from `right` and from `lower` all have the bits of `here`.
/// (Bits, not values: -0 and +0 differ, and such a block is then looked at cell by cell.)
bool EvenBlock(const float* right, const float* lower, float here) {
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

template <bool kFast>
void World::Impl::HeatBand(StepContext& c) {
  const detail::Tables& t = tables();
  // Which materials have nothing to do at temperature `calm_at` (the test of a single cell
  // below), for the last temperature a block of cells had.
  std::array<uint8_t, 256> calm{};
  float calm_at = std::numeric_limits<float>::quiet_NaN();
  for (int y = c.Bounds().y1; y >= c.Bounds().y0; --y) {
    const Rect b = c.Bounds();
    const Cell* row = &grid.At(0, y);
    const float* temp = &grid.Temperature(0, y);
    const float* below = &grid.Temperature(0, y + 1);
    int end = c.RightEnd(b.x1);
    for (int x = b.x0; x <= end; ++x) {
      const float here = temp[x];
      if (!kFast) {
        detail::UpdateHeat(c, x, y);
        end = c.RightEnd(b.x1);
        continue;
      }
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

}  // namespace sandfall
