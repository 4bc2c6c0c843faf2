// The standard benchmark scenes, made in code at any size, and the seed's naive algorithm that
// every figure is compared with. Shared by bench/ (Google Benchmark) and `sandfall bench`.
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

/// mix, sinking, busy, settled.
const std::vector<SceneInfo>& StandardScenes();
/// The scene of that name, or nullptr.
const SceneInfo* FindScene(const std::string& name);
/// Builds a standard scene at the given size; `def` gives seed, threads and materials. The
/// materials must include sand, water, oil and wall (and source and drain for busy).
World MakeScene(const std::string& name, int width, int height, const WorldDef& def);

/// Cells that hold a particle that can move (not empty, not static).
int64_t MovingParticles(const World& world);

/// The seed's program: one byte per cell, one top-to-bottom scan a step, a rule for solids
/// and a rule for liquids. It shows the seed's bug (a falling particle can move many times in
/// one step) and is the baseline speed.
class NaiveWorld {
 public:
  /// The same materials in the same cells, by kind: static -> wall, powder -> solid,
  /// liquid -> liquid, anything else -> empty.
  explicit NaiveWorld(const World& world);
  void Step();
  int64_t Particles() const;  ///< solids and liquids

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
