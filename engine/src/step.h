// The step's working parts: the grid with its chunks, the per-cell random stream, and the
// neighbour API the rule files (powders, liquids, gases, fire) are written against.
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
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "air.h"
#include "mix.h"
#include "planes.h"
#include "sandfall/engine.h"
#include "tables.h"

namespace sandfall::detail {

/// An inclusive rectangle of cells in world coordinates; empty when x0 > x1.
/// An empty one spans from +kFar to -kFar, so adding to it needs no test.
struct Rect {
  static constexpr int kFar = 1 << 28;
  int x0 = kFar, y0 = kFar, x1 = -kFar, y1 = -kFar;
  bool Empty() const { return x0 > x1 || y0 > y1; }
  [[gnu::always_inline]] void Add(int ax0, int ay0, int ax1, int ay1) {
    x0 = std::min(x0, ax0), y0 = std::min(y0, ay0);
    x1 = std::max(x1, ax1), y1 = std::max(y1, ay1);
  }
  void Add(const Rect& r) { Add(r.x0, r.y0, r.x1, r.y1); }
};

/// One 64x64 chunk's bookkeeping.
struct Chunk {
  // Marks waiting for an update, by the parity of the step they are for, and by writer: two
  // stripes of one pass may reach the same chunk from either side, and they have different
  // slots ((stripe / 2) % 2).
  Rect pending[2][2];
  int x0, y0, x1, y1;
  bool updated = false;  // updated during the current step
};

/// The cells and their planes, with a border wide enough that no rule ever reads outside (its
/// cells are edge cells).
struct Grid {
  int w = 0, h = 0, pad = 0, stride = 0;
  PlaneStore<Cell> cells;
#define SANDFALL_PLANE_STORE(Plane, member) PlaneStore<Plane::Value> member;
  SANDFALL_PLANES(SANDFALL_PLANE_STORE)
#undef SANDFALL_PLANE_STORE
  // One byte per cell, laid out as the planes: it moved or was made this step. Scratch, not a
  // plane: it is cleared at the end of every step. (Not a bit: stripes updated at once would
  // write to the same cache lines of a bitmap all the time.)
  PlaneStore<uint8_t> moved;
  // Whether any cell may hold charge in this step, or a battery or spark make some: false only
  // when the last step found none, made no battery or spark, and nothing changed from outside
  // since. Without, the sweep does not look for charge and moves carry none (ChargePlane), so a
  // world with no electricity pays almost nothing for it.
  bool charged = true;
  int cw = 0, ch = 0;  // chunks across and down
  std::vector<Chunk> chunks;

  /// Where cell (x, y) is in each of the arrays, from cell (0, 0).
  std::ptrdiff_t Index(int x, int y) const {
    return static_cast<std::ptrdiff_t>(y) * stride + x;
  }
  /// Cell (x, y) in every array.
  CellRef Ref(std::ptrdiff_t i) const {
    CellRef r;
    r.cell = cells.origin + i;
#define SANDFALL_PLANE_REF(Plane, member) \
  r.member = !Plane::kSparse || charged ? member.origin + i : nullptr;
    SANDFALL_PLANES(SANDFALL_PLANE_REF)
#undef SANDFALL_PLANE_REF
    r.moved = moved.origin + i;
    return r;
  }
  CellRef Ref(int x, int y) const {
    return Ref(Index(x, y));
  }
  Cell& At(int x, int y) {
    return cells.origin[y * stride + x];
  }
  const Cell& At(int x, int y) const {
    return cells.origin[y * stride + x];
  }
  float& Temperature(int x, int y) {
    return temperature.origin[y * stride + x];
  }
  const float& Temperature(int x, int y) const {
    return temperature.origin[y * stride + x];
  }
  Chunk& ChunkAt(int cx, int cy) {
    return chunks[static_cast<size_t>(cy * cw + cx)];
  }
};

/// Random bits for one cell's update, keyed by (seed, step, cell): the same wherever and
/// whenever the cell is updated, so neither threads nor sleeping change a result.
class CellRandom {
 public:
  void Reset(uint64_t key) { key_ = key, left_ = 0; }
  uint32_t Bits16() {
    if (left_ == 0) {
      bits_ = Mix64(key_);
      key_ += 0x9e3779b97f4a7c15ULL;
      left_ = 4;
    }
    uint32_t r = static_cast<uint32_t>(bits_ & 0xFFFF);
    bits_ >>= 16;
    --left_;
    return r;
  }
  bool Roll(Chance c) { return c >= kAlways || (c > kNever && Bits16() < c); }
  bool Bit() { return (Bits16() & 1) != 0; }
  /// Uniform in [lo, hi].
  int Range(int lo, int hi) {
    return lo + static_cast<int>((Bits16() * static_cast<uint32_t>(hi - lo + 1)) >> 16);
  }

 private:
  uint64_t key_ = 0, bits_ = 0;
  int left_ = 0;
};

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

// Rules, one file per family. Each updates the particle at (x, y), which has not moved yet
// this step.
void UpdatePowder(StepContext& c, int x, int y);
void UpdateLiquid(StepContext& c, int x, int y);
void UpdateGas(StepContext& c, int x, int y);
void UpdateFire(StepContext& c, int x, int y);
/// The four neighbours, clockwise from the one above.
inline constexpr int kNeighbours[4][2] = {{0, -1}, {1, 0}, {0, 1}, {-1, 0}};

/// Sets the particle at (x, y) burning (fire.cpp).
void Kindle(StepContext& c, int x, int y);
/// Whether the cell at (x, y) has air to burn with: an empty cell, a gas or a flame beside it.
bool HasAir(StepContext& c, int x, int y);
/// Heat, for the cell at (x, y), empty or not: exchanges heat with the cells to its right and
/// below, and applies what their temperatures do to them (heat.cpp).
void UpdateHeat(StepContext& c, int x, int y);
/// The effects of (x, y)'s temperature: a phase change, catching fire. True if replaced.
bool HeatRules(StepContext& c, int x, int y);
/// The blast of an exploding particle at (x, y).
void Explode(StepContext& c, int x, int y);
/// Burning, ignition and reactions, for any cell; returns true if the cell was replaced.
bool UpdateBurning(StepContext& c, int x, int y);
bool UpdateReactions(StepContext& c, int x, int y);
/// The at-rest reactions of a powder at (x, y) that cannot move this step; true if replaced.
bool AtRest(StepContext& c, int x, int y);

/// Ages a gas or fire particle; returns true if it reached the end of its life and was replaced.
bool AgeAndExpire(StepContext& c, int x, int y);
/// Rises (or sinks) one cell by buoyancy with a random sideways flicker; true if it moved.
bool Buoyant(StepContext& c, int x, int y);

/// Whether a powder or liquid at (x, y) can neither fall, sink nor slide: the cell below it
/// and both below it diagonally hold what it cannot pass into. True of most particles in a
/// pile or a pool, and cheap: it draws no random numbers. Stops the particle if it was moving.
inline bool Grounded(StepContext& c, int x, int y) {
  Cell& self = c.At(x, y);
  const Chance* sink = c.tables.sink.data() + self.material * 256u;
  const Cell* below = &c.At(x, y + 1);
  static_assert(kNever == 0);
  if ((sink[below[0].material] | sink[below[-1].material] | sink[below[1].material]) != kNever)
    return false;
  if (self.Speed() != 0) {
    self.SetSpeed(0);
    c.Awake(x, y);
  }
  return true;
}

/// A grain thrown into flight (by a blast) keeps its velocity in its cell: see `Cell::timer`.
/// Velocities are in quarter cells per step, and at most kMaxFlight on either axis.
inline constexpr int kMaxFlight = 24;
/// Whether a powder grain (not burning) is in flight.
inline bool Flying(const Cell& grain) {
  return grain.timer != 0 && !grain.Burning();
}
inline int FlightVx(const Cell& grain) {
  return grain.Speed() - 32;
}
inline int FlightVy(const Cell& grain) {
  return static_cast<int>(grain.timer) - 128;
}
/// Throws the grain with velocity (vx, vy), clamped to kMaxFlight.
inline void Launch(Cell& grain, int vx, int vy) {
  grain.timer = static_cast<uint8_t>(std::clamp(vy, -kMaxFlight, kMaxFlight) + 128);
  grain.SetSpeed(std::clamp(vx, -kMaxFlight, kMaxFlight) + 32);
}
/// Ends a flight: an ordinary grain again, falling (or rolling, once it lands) at `speed`.
inline void Ground(Cell& grain, int speed) {
  grain.timer = 0;
  grain.SetSpeed(speed);
}

/// Whether a grain of a powder is round (slips down knight's moves) rather than rough: fixed per
/// particle, by its shade, for a share of `p.round_share` / 256 of them.
inline bool RoundGrain(const Cell& grain, const Props& p) {
  return ((grain.shade * 167u + 13u) & 0xFF) < p.round_share;
}

/// Falls from the cell at `p` into the empty cell below it, accelerating: the particle goes
/// cell by cell, so nothing is jumped over, up to `distance` cells; one still falling gains
/// speed, up to `terminal`, and one that catches up with a falling particle falls on behind it
/// at its speed. Moves with all its planes and flags both cells as moved; returns how far it
/// fell. The caller marks the change.
[[gnu::always_inline]] inline int FallInto(CellRef p, std::ptrdiff_t stride, int distance,
                                           int terminal) {
  int k = 1;
  const Cell* q = p.cell + 2 * stride;
  for (; k < distance && q->material == 0; q += stride) ++k;
  Cell& self = *p.cell;
  const int faster = std::min(self.Speed() + kGravity, terminal);
  // Stopped short by `q`: behind a particle that is falling too (the grain ahead in a stream) it
  // keeps up with it, no faster; on what rests (speed 0, as the world's edge) it lands, and keeps
  // the speed it hit with for one step: a grain rolls on with it (UpdatePowder).
  const int ahead = q->Speed();
  self.SetSpeed(k == distance || ahead == 0 ? faster : std::min(faster, ahead));
  p.SwapWith(k * stride);
  return k;
}

/// Sinks the particle at `p` one cell into the lighter fluid below it with `chance`, drawn from
/// `rng`: if it goes, swaps the two cells in every plane and flags both as moved. Returns
/// whether it went; the caller marks the change, or keeps the particle awake (it lost the roll).
[[gnu::always_inline]] inline bool SinkInto(CellRandom& rng, Chance chance, CellRef p,
                                            std::ptrdiff_t stride) {
  if (!rng.Roll(chance)) return false;
  p.SwapWith(stride);
  return true;
}

/// Falls from (x, y) into the empty cell below (FallInto); y is updated to where it is now.
[[gnu::always_inline]] inline void FreeFall(StepContext& c, int x, int& y) {
  const CellRef p = c.grid.Ref(x, y);
  const int k =
      FallInto(p, c.grid.stride, c.fall_distance[p.cell->Speed()], c.PropsOf(*p.cell).terminal);
  c.Changed(x, y, x, y + k);
  y += k;
}

/// A liquid particle of `material` that moved from (x, y), the cell at `gap`, leaves a gap: the
/// same liquid beside and above it wanders again, with its calm counter lowered to `calm` (one
/// more than the mover's). A plateau so erodes from its edge inwards; and since every wake hands
/// on a higher count, waves of wakes die out. The move marked the cells within reach of the gap
/// for the next step, so the woken ones need no marks of their own; and with none to make, the
/// wake takes no branch (the neighbours of a falling crowd are a random mix): every neighbour's
/// timer is written back, lowered or not.
[[gnu::always_inline]] inline void WakeAround(StepContext& c, Cell* gap, uint8_t material,
                                              int calm) {
  auto wake = [&](Cell& n) {
    const uint32_t timer = n.timer;
    const bool woken = (n.material == material) & !n.Burning() & (static_cast<int>(timer) > calm);
    // A select by mask: written as `woken ? calm : timer`, the compiler makes it a branch.
    const uint32_t mask = 0u - static_cast<uint32_t>(woken);
    n.timer = static_cast<uint8_t>((static_cast<uint32_t>(calm) & mask) | (timer & ~mask));
  };
  wake(gap[-1]);
  wake(gap[1]);
  wake(gap[-c.grid.stride]);
}
inline void WakeAround(StepContext& c, int x, int y, uint8_t material, int calm) {
  WakeAround(c, &c.At(x, y), material, calm);
}

/// How a falling particle fared this step.
enum class Fall { kBlocked, kHeld, kMoved };
/// Falls straight down, accelerating, or sinks into a lighter fluid below. Shared by powders
/// and liquids. On kMoved, (x, y) is updated to where the particle is now.
Fall FallDown(StepContext& c, int& x, int& y);
/// Slides to a free diagonal below, in random order. On kMoved, x and y are updated.
Fall SlideDiagonal(StepContext& c, int& x, int& y);

}  // namespace sandfall::detail
