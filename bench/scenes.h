// The standard benchmark scenes, made in code (the demo from its picture) at any size, the
// count of particle updates, and the seed's naive algorithm as a historical reference. Shared by
// bench/ (Google Benchmark) and `sandfall bench`.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sandfall/engine.h"

namespace sandfall::bench {

struct SceneInfo {
  std::string name;
  int width, height;  // default size
  int warmup;         // steps run before timing
  std::string description;
};

/// mix, sinking, busy, settled, bodies, blast, bodies_frozen, bodies_busy, demo.
const std::vector<SceneInfo>& StandardScenes();
/// The scene of that name, or nullptr.
const SceneInfo* FindScene(const std::string& name);
/// Builds a standard scene at the given size; `def` gives seed, threads and materials. The
/// materials must include sand, water, oil and wall (and source and drain for busy, and every
/// material of the demo's picture for demo).
World MakeScene(const std::string& name, int width, int height, const WorldDef& def);

/// What StepCounted() counted.
struct ParticleUpdates {
  int64_t updates = 0;     ///< particle updates over all the steps (see StepCounted)
  double particles = 0.0;  ///< moving particles (not empty, not static) at the start of a step,
                           ///< averaged over the steps
};

/// Steps `world` `steps` times and counts particle updates as The Powder Toy means them (every
/// particle it updates in a frame is one), less the particles asleep: in each step, the moving
/// particles (powder, liquid, gas, fire) of every chunk whose cells or temperatures that step
/// changed. A chunk where nothing changed was asleep, or found nothing to do and sleeps from
/// the next step. Reads every cell after each step that woke a chunk: not for timed loops.
ParticleUpdates StepCounted(World& world, int steps);

/// The seed's program: one byte per cell, one top-to-bottom scan a step, a rule for solids
/// and a rule for liquids. Kept as a historical reference only, never as a speed peer: its
/// bug (a falling particle can move many times in one step) settles a world in its first step,
/// after which it scans a world at rest.
class NaiveWorld {
 public:
  /// The same materials in the same cells, by kind: static -> wall, powder -> solid,
  /// liquid -> liquid, anything else -> empty.
  explicit NaiveWorld(const World& world);
  void Step();

 private:
  enum : uint8_t { kEmpty, kWall, kSolid, kLiquid };
  uint8_t& At(int x, int y) { return cells_[static_cast<size_t>(y) * w_ + x]; }
  bool Free(int x, int y) { return x >= 0 && x < w_ && y < h_ && At(x, y) == kEmpty; }
  void UpdateSolid(int x, int y);
  void UpdateLiquid(int x, int y);
  uint32_t Random();

  int w_, h_;
  std::vector<uint8_t> cells_;
  uint32_t rng_ = 2463534242u;
};

}  // namespace sandfall::bench
