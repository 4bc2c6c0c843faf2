// The air as one of the world's systems: its field (air.h); by chunk, whether the cells must be
// read again for the air's blocking and fans; and the air pass at the start of each step, which
// reads them, steps the field and lets its wind carry what is loose and its pressure break what
// is brittle. The world's layers and hash reach the field as a coarse plane (the last section
// below; World::Impl registers it in SANDFALL_COARSE_PLANES).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "step.h"

namespace sandfall::detail {

class AirSystem {
 public:
  /// The field. Painting, the wind brush and the particles of the sweep act on it directly.
  Air field;

  /// Sizes the field and the flags for `grid`; every chunk is read at the first pass.
  void Resize(const Grid& grid);
  /// The cells of a box (world cells, inclusive) changed what they do to the air: they are read
  /// again at the next pass.
  void Dirty(const Grid& grid, int x0, int y0, int x1, int y1);
  /// They may have, in a way that matters to still air only once it stirs (as where liquid
  /// moved): they are read when air moves near them.
  void Stale(const Grid& grid, int x0, int y0, int x1, int y1);
  /// The flags Dirty sets, for the sweep, where a cell changes what it does to the air.
  std::atomic<uint8_t>* DirtyFlags() { return dirty_.get(); }

  /// The pass at the start of step `step`: the blocking and fans read anew where cells changed,
  /// the field stepped, and what its wind and pressure do to the particles. Each chunk's box of
  /// cells it moved or broke is given to `moved`, to be updated in this step and the next.
  void Pass(Grid& grid, const Tables& t, uint64_t step, uint64_t seed, bool sleep,
            const std::function<void(const Rect&)>& moved);

  // [SECTION] As a coarse plane: fields of floats, one value an air cell of kLayerCell cells.
  static constexpr int kLayerCell = kAirCell;
  static constexpr std::span<const char* const> LayerNames() { return Air::kFieldNames; }
  LayerView Layer(int f) const;
  /// Replaces field f with `values`; "" or what is wrong with them.
  std::string RestoreLayer(int f, std::span<const float> values) {
    return field.RestoreField(f, values);
  }
  void ResetLayer(int f) { field.ResetField(f); }
  /// Mixes the air into a hash `h` of the cells (FNV-1a), if it moves anywhere: a world whose air
  /// is still hashes as the cells alone.
  uint64_t Hash(uint64_t h) const;

 private:
  /// Reads the blocking and fans of the chunks whose cells changed.
  void ReadCells(const Grid& grid, const Tables& t, uint64_t step);
  /// Reads air cell (ax, ay) from its world cells.
  void ReadAirCell(const Grid& grid, const Tables& t, int ax, int ay);
  /// What the wind and pressure over chunk (cx, cy) do to its particles; the box they changed.
  Rect ActOnChunk(Grid& grid, const Tables& t, StepContext& c, int cx, int cy, bool windy,
                  bool pressed);

  std::unique_ptr<std::atomic<uint8_t>[]> dirty_;
  std::vector<uint8_t> stale_;
};

}  // namespace sandfall::detail
