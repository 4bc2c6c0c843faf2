// The step's context: what a stripe's task holds while it updates cells, and how it marks what
// a change reaches (the grid is cell_grid.h, the random numbers cell_random.h, the rules rules.h).
//
// Order and sleeping. A step updates vertical stripes 128 cells wide in two passes: every
// other stripe in the first, the rest in the second, so the stripes of one pass lie a whole
// stripe apart and run on threads at once; a stripe of the second pass waits only for the two
// of the first beside it, the only ones it touches. Where the stripes start, and which pass goes
// first, are drawn at random each step: the two sides of a stripe's edge are not interleaved row by
// row within a step, and an edge that stayed put would show (a cliff of sand there stays
// vertical). Inside a stripe, rows go bottom to top, each in a direction drawn at random for
// the row and the step.
//
// Every 64x64 chunk keeps a rectangle of cells that may change; a change at a cell marks the
// cells within `reach` of it (the cells whose rules read it), both for the rest of this step
// and for the next; a cell that only changed itself, or lost a roll, is marked for the next
// step. A cell outside every rectangle would do nothing if updated, so skipping it gives
// exactly the result of updating everything. A chunk cut by a stripe's edge is updated in two
// parts, each stripe taking the part of its marks that lies inside it. A stripe updates one
// band (its part of a chunk row) at a time, as one rectangle: a change widens that rectangle
// and a running box of changes, which is marked (with its reach) for the next step when the
// band is done; only what a change reaches above the band or beyond the stripe's sides is
// marked for later in the step at once.
#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "air.h"
#include "cell_grid.h"
#include "cell_random.h"
#include "tables.h"

namespace sandfall::detail {

/// How far a particle falling at `speed` quarter cells per step goes on step `step`: at least
/// one cell. The distance depends only on the speed and the step, so particles that fall
/// together (a released block) move together.
constexpr int FallDistance(int speed, uint64_t step) {
  const int phase = static_cast<int>(step & 3);
  return std::max(1, (((phase + 1) * speed) >> 2) - ((phase * speed) >> 2));
}
/// FallDistance() by step % 4 and speed.
inline constexpr auto kFallDistance = [] {
  std::array<std::array<uint8_t, 64>, 4> d{};
  for (int phase = 0; phase < 4; ++phase)
    for (int s = 0; s < 64; ++s) d[phase][s] = static_cast<uint8_t>(FallDistance(s, phase));
  return d;
}();

/// Width of a stripe, cells. Stripes of one pass are this far apart, more than twice the
/// furthest a stripe's writes and marks reach beyond its edges.
inline constexpr int kStripeWidth = 128;
static_assert(kStripeWidth > 2 * (2 * kMaxReach + 2), "stripes of one pass must never meet");

/// Where a row of a band's bounds ends, from `end` on the right (dir 1) or the left (dir -1),
/// once the changes made so far in the band (`changed`, marking cells within `reach`) have
/// widened it.
inline int RowEnd(int dir, int end, const Rect& changed, const Rect& band, int reach) {
  return dir > 0 ? std::max(end, std::min(changed.x1 + reach, band.x1))
                 : std::min(end, std::max(changed.x0 - reach, band.x0));
}

/// Share of its velocity a grain in flight gives the air over it as wind, per step: a spray of
/// grains thrown by a blast pulls the air along behind it (a grain flying at 6 cells per step
/// adds a wind of 0.06 cells per step each step).
inline constexpr float kDragShare = 0.01f;

/// What one task (a stripe) needs to update cells.
class StepContext {
 public:
  StepContext(Grid& grid, const Tables& tables, uint64_t step, uint64_t step_key, int slot, int lo,
              int hi)
      : grid(grid),
        tables(tables),
        step(step),
        lo(lo),
        hi(hi),
        fall_distance(kFallDistance[step & 3].data()),
        step_key_(step_key),
        slot_(slot),
        reach_(tables.reach) {}

  Grid& grid;
  const Tables& tables;
  const uint64_t step;
  const int lo, hi;  // the stripe's columns, inclusive
  CellRandom rng;
  const uint8_t* const fall_distance;  // FallDistance() of each speed on this step
  // The band being updated: its bounds, the cells marked to update, and the cells changed and
  // kept awake in it (the first widen the update, both are marked for the next step). Empty
  // bounds outside a band.
  Rect band, work, changed, awake;
  // The world's air, for what the particles give it (Gain), and its chunks' flags: set where a
  // cell changed what it does to the air (blocks it, drives it), so the air's blocking is
  // rebuilt there before the next step.
  Air* air = nullptr;
  std::atomic<uint8_t>* air_dirty = nullptr;

  /// Gives the air over (x, y) `pressure` air units at the start of the next step.
  void GiveAir(int x, int y, float pressure) {
    if (air != nullptr) air->Gain(x / kAirCell, y / kAirCell, pressure, 0.0f, 0.0f);
  }
  /// A particle at (x, y) moving at (vx, vy) cells per step drags the air over it along: it gives
  /// the air kDragShare of its velocity as wind.
  void DragAir(int x, int y, float vx, float vy) {
    if (air != nullptr)
      air->Gain(x / kAirCell, y / kAirCell, 0.0f, vx * kDragShare, vy * kDragShare);
  }
  /// A hot gas or flame at (x, y) warms the air it fills, which then wants more room: it gives
  /// the air pressure as its material's hot_pressure says.
  void HotGasPressure(int x, int y, const Props& p) {
    if (p.hot_pressure == 0.0f) return;
    const float above = Temperature(x, y) - tables.props[0].temperature;
    if (above > 0.0f) GiveAir(x, y, above * p.hot_pressure);
  }
  // Where a rigid cell stopped being one this step (grid indices), for the rigid bodies to look
  // at before the next (bodies.cpp); null when the world has no bodies.
  std::vector<std::ptrdiff_t>* lost = nullptr;
  int64_t charges = 0;  // cells that held charge, and sparks made (StepStats::charges)

  // -- cells --------------------------------------------------------------------------------
  Cell& At(int x, int y) { return grid.At(x, y); }
  float& Temperature(int x, int y) { return grid.Temperature(x, y); }
  const Props& PropsOf(const Cell& c) const { return tables.props[c.material]; }
  const Props& PropsAt(int x, int y) { return tables.props[At(x, y).material]; }

  bool Moved(int x, int y) const { return grid.moved.origin[grid.Index(x, y)] != 0; }
  void SetMoved(int x, int y) { grid.moved.origin[grid.Index(x, y)] = 1; }

  /// Starts the update of cell (x, y): keys its random stream.
  void Begin(int x, int y) {
    rng.Reset(step_key_ ^ (static_cast<uint64_t>(y * grid.w + x) * 0xd1b54a32d192ed03ULL));
  }
  /// Keys the random stream of what a pulse in cell (x, y) does, apart from its motion's.
  void BeginCharge(int x, int y) {
    rng.Reset(step_key_ ^ 0x6a09e667f3bcc909ULL ^
              (static_cast<uint64_t>(y * grid.w + x) * 0xbf58476d1ce4e5b9ULL));
  }
  /// Keys the random stream of what heat does to cell (x, y), apart from its motion's.
  void BeginHeat(int x, int y) {
    rng.Reset(~step_key_ ^ (static_cast<uint64_t>(y * grid.w + x) * 0x9e3779b97f4a7c15ULL));
  }

  /// A new particle of `material` with a random shade, life and direction. Empty is all zero.
  Cell Fresh(int material) {
    if (material == 0) return Cell{};
    const Props& p = tables.props[static_cast<size_t>(material)];
    Cell c;
    c.material = static_cast<uint8_t>(material);
    c.shade = static_cast<uint8_t>(rng.Bits16());
    if (p.life_max > 0) c.timer = static_cast<uint8_t>(rng.Range(p.life_min, p.life_max));
    if (rng.Bit()) c.state |= Cell::kRight;
    return c;
  }

  // -- changes ------------------------------------------------------------------------------
  /// Exchanges cells (x, y) and (nx, ny), in every plane; both count as moved.
  [[gnu::always_inline]] void Swap(int x, int y, int nx, int ny) {
    const std::ptrdiff_t i = grid.Index(x, y);
    grid.Ref(i).SwapWith(grid.Index(nx, ny) - i);
    Changed(std::min(x, nx), std::min(y, ny), std::max(x, nx), std::max(y, ny));
  }
  /// Puts a new particle of `material` at (x, y), at the material's own temperature (a
  /// flame, a poured particle): it waits for the next step.
  void Spawn(int x, int y, int material) {
    Replace(x, y, Fresh(material));
    Temperature(x, y) = tables.props[static_cast<size_t>(material)].temperature;
  }
  /// Turns the particle at (x, y) into a new one of `material` (a change of phase, a reaction,
  /// burning out), keeping its temperature if the new material can have it, else taking the
  /// new material's own (steam from water on a flame is as hot as steam): a product never
  /// changes back at once. It waits for the next step.
  void Become(int x, int y, int material) {
    Replace(x, y, Fresh(material));
    const Props& p = tables.props[static_cast<size_t>(material)];
    float& temp = Temperature(x, y);
    if (temp >= p.hot_at || temp <= p.cold_at || (p.flammable && temp >= p.ignites_at))
      temp = p.temperature;
  }
  /// Replaces cell (x, y) with `c`, keeping its temperature; it waits for the next step.
  void Replace(int x, int y, Cell c) {
    if (tables.props[At(x, y).material].air != tables.props[c.material].air && air_dirty)
      air_dirty[(y >> 6) * grid.cw + (x >> 6)].store(1, std::memory_order_relaxed);
    if (lost != nullptr &&
        detail::EndsSupport(tables.props[At(x, y).material], tables.props[c.material]))
      lost->push_back(grid.Index(x, y));
    if (tables.props[c.material].makes_charge) ++charges;  // the next step looks for charge
    At(x, y) = c;
    SetMoved(x, y);
    Changed(x, y, x, y);
  }
  /// Cells in the box changed what their neighbours read (material or burning): the cells
  /// within reach update for the rest of this step and the next.
  [[gnu::always_inline]] void Changed(int x0, int y0, int x1, int y1) {
    changed.Add(x0, y0, x1, y1);
    MarkBeyondBand(x0, y0, x1, y1);
  }
  /// The part of Changed() outside the band. Cells outside the band still to be updated in
  /// this step: above it, and in the stripes to either side. (Below it, this stripe is done.)
  /// Inside, Bounds() widens to the change. They are gathered, one box above the band and one
  /// to either side, and marked when the band is done: nothing outside the band is updated
  /// before that.
  [[gnu::always_inline]] void MarkBeyondBand(int x0, int y0, int x1, int y1) {
    const int bx0 = x0 - reach_, by0 = y0 - reach_, bx1 = x1 + reach_, by1 = y1 + reach_;
    if (by0 < band.y0) above_.Add(bx0, by0, bx1, band.y0 - 1);
    if (bx0 < band.x0) left_.Add(bx0, std::max(by0, band.y0), band.x0 - 1, by1);
    if (bx1 > band.x1) right_.Add(band.x1 + 1, std::max(by0, band.y0), bx1, by1);
  }
  /// The cells of the band to update: what was marked, and all within reach of a change.
  Rect Bounds() const {
    Rect r = work;
    r.Add(std::max(changed.x0 - reach_, band.x0), std::max(changed.y0 - reach_, band.y0),
          std::min(changed.x1 + reach_, band.x1), std::min(changed.y1 + reach_, band.y1));
    return r;
  }
  /// Where a row of the bounds ends on the right (from x1), once the changes made so far in
  /// the band have widened it.
  int RightEnd(int x1) const { return RowEnd(1, x1, changed, band, reach_); }
  int Reach() const { return reach_; }
  /// Cell (x, y) changed only itself (a timer, its speed) or lost a roll: update it next step.
  void Awake(int x, int y) { awake.Add(x, y, x, y); }

  /// At the end of a band: marks what its changes reach outside it for the rest of this step,
  /// and what they reach, with the cells kept awake, for the next step.
  void FinishBand() {
    const int here = static_cast<int>(step & 1), next = here ^ 1;
    for (Rect* r : {&above_, &left_, &right_}) {
      if (!r->Empty()) Mark(here, r->x0, r->y0, r->x1, r->y1);
      *r = Rect{};
    }
    if (!changed.Empty())
      Mark(next, changed.x0 - reach_, changed.y0 - reach_, changed.x1 + reach_,
           changed.y1 + reach_);
    if (!awake.Empty()) Mark(next, awake.x0, awake.y0, awake.x1, awake.y1);
  }

 private:
  /// Adds the box, clipped to the world, to the marks of every chunk it touches.
  void Mark(int parity, int bx0, int by0, int bx1, int by1) {
    bx0 = std::max(bx0, 0), by0 = std::max(by0, 0);
    bx1 = std::min(bx1, grid.w - 1), by1 = std::min(by1, grid.h - 1);
    if (bx0 > bx1 || by0 > by1) return;
    for (int cy = by0 >> 6; cy <= (by1 >> 6); ++cy) {
      for (int cx = bx0 >> 6; cx <= (bx1 >> 6); ++cx) {
        Chunk& k = grid.ChunkAt(cx, cy);
        k.pending[parity][slot_].Add(std::max(bx0, k.x0), std::max(by0, k.y0), std::min(bx1, k.x1),
                                     std::min(by1, k.y1));
      }
    }
  }

  const uint64_t step_key_;
  const int slot_;
  const int reach_;
  Rect above_, left_, right_;  // marks for this step outside the band, made when it is done
};

}  // namespace sandfall::detail
