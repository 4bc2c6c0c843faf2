// World::Impl: what a World holds, shared by the files that each do one part of it: storage,
// hashing and counts (world.cpp), the step's schedule over threads (schedule.cpp), the sweep of
// a stripe's bands and rows (sweep.cpp), painting (paint.cpp) and charge (electricity.cpp); and
// its systems, each a member with its own header: the air (air_system.h) and the rigid bodies
// (world_bodies.h).
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <vector>

#include "air_system.h"
#include "step.h"
#include "thread_pool.h"
#include "world_bodies.h"

namespace sandfall {
namespace bodies {
struct Point;
}  // namespace bodies

/// The systems of World::Impl that the world's layers and hash carry as planes coarser than a
/// cell: X(type, member). Each gives LayerNames(), kLayerCell, Layer(f), RestoreLayer(f, floats),
/// ResetLayer(f) and Hash(h) (see detail::AirSystem), and layers.cpp carries them all.
#define SANDFALL_COARSE_PLANES(X) X(::sandfall::detail::AirSystem, air)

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
  detail::AirSystem air;
  // [SECTION] Rigid bodies (world_bodies.h)
  detail::WorldBodies bodies;
  /// What the bodies see of this world (world_bodies.cpp), made when they need it.
  struct BodiesHost;
  detail::WorldBodies::MakeHost BodiesHostMaker();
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
      bodies.LostOutside(grid.Index(x, y));
  }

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
