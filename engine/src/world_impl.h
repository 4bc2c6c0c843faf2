// World::Impl: what a World holds, shared by the files that each do one part of it: storage,
// hashing and counts (world.cpp), the step's schedule over threads (schedule.cpp), the sweep of
// a stripe's bands and rows (sweep.cpp), painting (paint.cpp), charge (electricity.cpp) and the
// rigid bodies' part (bodies.cpp).
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <vector>

#include "step.h"
#include "thread_pool.h"

namespace sandfall {
namespace detail {
class BodySystem;
}  // namespace detail
namespace bodies {
struct Point;
}  // namespace bodies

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
  // The air (air.h), and by chunk whether its cells may have changed what they do to the air
  // since its blocking was last read from them.
  detail::Air air;
  std::unique_ptr<std::atomic<uint8_t>[]> air_dirty;
  // By chunk: whether its cells moved since its blocking was last read. Liquids block the air
  // cells they fill and move all the time, so they are read again only where the air is awake.
  std::vector<uint8_t> air_stale;
  // [SECTION] Rigid bodies (bodies.h)
  /// By stripe: where rigid cells stopped being rigid during the step (StepContext::lost).
  std::vector<std::vector<std::ptrdiff_t>> lost;
  /// ... and outside it (painting over them), in grid indices.
  std::vector<std::ptrdiff_t> lost_outside;
  /// What the body brush painted since the last step (one stroke), which becomes bodies: its
  /// cells (grid indices); past kMaxBodies bodies of kMaxBodyCells cells, only that there was
  /// more, and the whole stroke stays static. So a stroke over the whole world lists few cells.
  std::vector<std::ptrdiff_t> painted_bodies;
  bool painted_too_big = false;
  /// Notes cell (x, y) painted with the body brush.
  void PaintedBody(int x, int y) {
    if (painted_too_big) return;
    painted_too_big = painted_bodies.size() >= size_t{kMaxBodies} * kMaxBodyCells;
    if (painted_too_big)
      painted_bodies = {};
    else
      painted_bodies.push_back(grid.Index(x, y));
  }
  /// Pieces the body brush painted that the last BodiesBefore left static (StepStats).
  int bodies_refused = 0;
  struct BodiesDeleter {
    void operator()(detail::BodySystem* b) const;
  };
  /// The rigid bodies, their Box2D world and their part of the step; null until the first
  /// loose piece.
  std::unique_ptr<detail::BodySystem, BodiesDeleter> bodies;
  /// What the bodies see of this world (bodies.cpp).
  struct BodiesHost;
  /// The bodies' step (detail::BodySystem's Before, Physics and After): before the cells' step,
  /// with what was lost and painted since the last, the bodies made if there is anything for
  /// them to do, returning whether Box2D steps; beside the cells' step, Box2D's; after it, the
  /// bodies written back.
  bool BodiesBefore();
  void BodiesPhysics();
  void BodiesAfter();
  /// Turns the cell at p into its material's crumbles_into from outside the step (a body's cell
  /// broken off or crumbled, a pane broken), marking its chunk and its air.
  void Crumble(bodies::Point p, uint64_t salt);
  /// Whether the cell at grid index `i` holds charge or makes it: one moved or changed from
  /// outside the step makes the step look for charge again (Grid::charged).
  bool Charged(std::ptrdiff_t i) const {
    return grid.charge.origin[i] != 0 || tables().props[grid.cells.origin[i].material].makes_charge;
  }
  /// Cell (x, y) is about to become `material` from outside the step: if that ends a rigid or
  /// anchored cell, the bodies look at what it held up.
  void NoteLost(int x, int y, uint8_t material) {
    const auto& props = tables().props;
    if (def.bodies && detail::EndsSupport(props[grid.At(x, y).material], props[material]))
      lost_outside.push_back(grid.Index(x, y));
  }
  /// Drops every body (a snapshot replaced the cells): their cells stay, as static cells.
  void ForgetBodies() {
    bodies.reset();
    for (auto& l : lost) l.clear();
    lost_outside.clear();
    ForgetPaintedBodies();
  }
  void ForgetPaintedBodies() {
    painted_bodies.clear();
    painted_too_big = false;
  }
  /// The bodies as World::Bodies gives them, and World::RestoreBodies (bodies.cpp).
  std::vector<BodyInfo> BodyList() const;
  void RestoreBodies(std::span<const BodyInfo> list);

  /// An empty world of `d`'s size (world.cpp); throws std::invalid_argument.
  explicit Impl(const WorldDef& d);

  const detail::Tables& tables() const { return materials->tables(); }
  float AirTemperature() const { return tables().props[0].temperature; }

  /// Every plane of the cell at `i` as a new particle of `material` has it (its temperature).
  void FreshPlanes(std::ptrdiff_t i, uint8_t material) {
#define SANDFALL_PLANE_FRESH(Plane, member) \
  grid.member.origin[i] = Plane::Fresh(tables(), material);
    SANDFALL_PLANES(SANDFALL_PLANE_FRESH)
#undef SANDFALL_PLANE_FRESH
  }
  /// The cell at `i` emptied: air, in every plane.
  void Empty(std::ptrdiff_t i) {
    grid.cells.origin[i] = Cell{};
    FreshPlanes(i, 0);
  }

  /// Marks a box that changed from outside the step (painting), for the next step; and, unless
  /// only particles moved in it, for a new read of the air's blocking. With `and_next`, for the
  /// step after it too (the air pass moves particles at the start of a step, and a particle it
  /// moved is not updated in that step, so it has to be in the next).
  void MarkOutside(int x0, int y0, int x1, int y1, bool air_too = true, bool and_next = false);
  /// The chunk marks alone of MarkOutside, for a change that brings no charge and blocks no
  /// air (the wind moving particles): the next step need not look for charge because of it.
  void MarkCells(int x0, int y0, int x1, int y1, bool and_next);

  // [SECTION] The schedule (schedule.cpp)
  /// One step: both passes of stripes on the threads, then EndStep on every chunk row.
  void StepOnce();
  /// After both passes, for chunk row `cy`: clears the moved flags and this step's marks.
  void EndStep(int cy);

  // [SECTION] The air (air_pass.cpp)
  /// At the start of each step: the air's blocking and fans read anew where cells changed, the
  /// air stepped, and what its wind and pressure do to the particles.
  void AirPass();
  /// Mixes the air into a hash `h` of the cells (FNV-1a), if it moves anywhere: a world whose air
  /// is still hashes as the cells alone.
  uint64_t HashAir(uint64_t h) const;
  /// Marks the chunks of a box (world cells, inclusive) for a new read of the air's blocking.
  void DirtyAir(int x0, int y0, int x1, int y1);
  /// Marks them to be read once air moves near them (as where liquid moved): for a change that
  /// matters to still air only when it stirs.
  void StaleAir(int x0, int y0, int x1, int y1);

  // [SECTION] The sweep (sweep.cpp)
  /// Updates stripe `j`: the columns from j * kStripeWidth - offset, kStripeWidth of them,
  /// one band (the stripe's part of a chunk row) at a time, bottom band first.
  void UpdateStripe(int j, int offset, uint64_t step_key);
  /// Updates the band's cells, bottom row first, then their heat.
  void UpdateBand(detail::StepContext& c, StepStats& st);
  /// Updates row y of the band, rightward (kDir 1) or leftward (-1); returns the cells visited.
  template <int kDir, bool kCharged>
  int UpdateRow(detail::StepContext& c, int y, int bx0, int bx1);
  /// The same with no fast path: every particle through its rule (WorldDef::fast_paths off).
  template <int kDir>
  int UpdateRowByRule(detail::StepContext& c, int y, int bx0, int bx1);
  /// Electric charge over the band's bounds, after its particles have moved (electricity.h).
  void ChargeBand(detail::StepContext& c);
  /// Heat over the band's bounds, after its particles have moved.
  template <bool kFast>
  void HeatBand(detail::StepContext& c);

  // [SECTION] Painting (paint.cpp)
  /// Paints `material` on the cells of the box where `inside` holds, as the brush allows.
  /// `row`, if given, narrows row y to the cells from..to: it must keep every cell where
  /// `inside` holds, and saves the time of testing the others.
  int64_t PaintWhere(int x0, int y0, int x1, int y1, int material, const Brush& brush,
                     const std::function<bool(int, int)>& inside,
                     const std::function<void(int, int&, int&)>& row = {});

  /// The random stream for cells made outside the step (painting, loading).
  Cell FreshOutside(int x, int y, int material, uint64_t salt) {
    detail::StepContext c(grid, tables(), step, detail::Mix64(def.seed ^ detail::Mix64(salt)), 0, 0,
                          grid.w - 1);
    c.Begin(x, y);
    return c.Fresh(material);
  }
};

}  // namespace sandfall
