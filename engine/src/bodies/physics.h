// Physics: the rigid bodies' world, a Box2D 2.4 world kept in the grid's units (cells, steps):
// dynamic bodies made of a piece's convex polygons, and the static world's outline rebuilt per
// chunk where it changed. Box2D stays behind this header.
#pragma once

#include <cstdint>
#include <memory>
#include <span>

#include "bodies/mask.h"
#include "bodies/placement.h"
#include "bodies/shapes.h"

namespace sandfall::bodies {

/// Options of a Physics world; the defaults match the engine's step.
struct PhysicsDef {
  float gravity = 0.25f;        ///< cells/step^2 downwards: the engine's kGravity (1/4 cell)
  float steps_per_second = 60;  ///< one Box2D step per simulation step of 1/60 s
  /// Box2D's metre, in cells. Box2D is tuned for moving shapes of 0.1 to 10 m; at 10 cells a
  /// metre a body of 1 to 100 cells across is in that range, a step moves at most Box2D's 2 m
  /// (20 cells) and its 0.005 m slop is a twentieth of a cell.
  float cells_per_meter = 10;
  int velocity_iterations = 8;  ///< Box2D's recommended
  int position_iterations = 3;
  float friction = 0.6f;     ///< between bodies and the world, 0..1
  float restitution = 0.0f;  ///< bounce, 0..1
  bool sleep = true;         ///< bodies at rest for 0.5 s sleep until something touches them
  int chunk_size = 64;       ///< cells: the static world's outline is rebuilt per chunk
  float tolerance = 0.9f;    ///< cells: Douglas-Peucker on the static outline
};

/// A body's state read back from Box2D, in grid units.
struct BodyState {
  Pose pose;                   ///< origin in the grid, cells; angle, radians
  float vx = 0.0f, vy = 0.0f;  ///< of its centre of mass, cells/step
  float cx = 0.0f, cy = 0.0f;  ///< its centre of mass in the grid, cells
  float spin = 0.0f;           ///< radians/step
  bool awake = false;          ///< false once Box2D has put the body to sleep
};

/// The Box2D world of the rigid bodies. Deterministic: the same calls in the same order give
/// the same states, bit for bit, on the same build (one thread; no -march=native, no fused
/// multiply-add in this module).
class Physics {
 public:
  /// A world of width x height cells, walled in on its four sides.
  Physics(const PhysicsDef& def, int width, int height);
  ~Physics();
  Physics(const Physics&) = delete;
  Physics& operator=(const Physics&) = delete;

  /// A dynamic body of `polygons` (cell lattice points relative to its origin) at `pose`,
  /// density kg/m^3 as in the materials file, its centre of mass moving at (vx, vy) cells/step
  /// (as State gives it). Returns its id, from 0.
  int AddBody(std::span<const ConvexPolygon> polygons, float density, const Pose& pose,
              float vx = 0.0f, float vy = 0.0f, float spin = 0.0f);
  /// Takes a body out of the world; its id is not reused.
  void RemoveBody(int id);
  BodyState State(int id) const;
  /// Wakes a body or puts it to sleep (a body loaded from a save as it was).
  void SetAwake(int id, bool awake);
  /// Sets a body's velocity (cells/step, as State gives it) and spin (radians/step), waking it.
  void SetVelocity(int id, float vx, float vy, float spin);
  /// Buoyancy and drag for the next step: liquid of density `density` (kg/m^3) up to `surface`
  /// (a row of the grid, cells from its top) pushes the body up with the weight of the liquid its
  /// shapes displace below that, at their pose now, at the centroid of that part of them; and
  /// while it is in the liquid the body loses a share of its speed per step `drag` (0..1) times
  /// the share of its area under the surface. Returns that share.
  float SetBuoyancy(int id, float surface, float density, float drag);
  /// No liquid round the body: no buoyancy, no drag.
  void Dry(int id);
  /// The blow other bodies gave a body in the last step: the normal impulses of its contacts
  /// with them, less those of the step before (a load at rest is no blow), over its mass, a
  /// change of speed in cells/step (0 for none), and where, in grid cells (the contact points,
  /// weighted by their impulses).
  struct Struck {
    float speed = 0.0f, x = 0.0f, y = 0.0f;
  };
  Struck StruckBy(int id) const;
  int Bodies() const;        ///< ids handed out so far
  float Mass(int id) const;  ///< Box2D's mass: density / 1000 x area in m^2

  /// Rebuilds the static collision outline of the cells with kSolid in `solid` (a view of the
  /// whole world) for the chunks flagged in `changed` (one byte per chunk, row by row, chunks
  /// of chunk_size cells). A chunk's outline along its sides depends on its neighbours' cells,
  /// so their outlines are traced again too, and replaced only if they differ. Returns the
  /// number of chunks whose shapes were replaced.
  int UpdateStatic(const MaskView& solid, std::span<const uint8_t> changed);
  /// Static chains the chunk (cx, cy) holds now.
  int StaticChains(int cx, int cy) const;

  /// One step of 1/steps_per_second s.
  void Step();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sandfall::bodies
