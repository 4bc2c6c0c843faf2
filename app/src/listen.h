// What the sound hears: the cells in view, counted into an audio::Scene (fire, flowing and
// falling liquid, liquid touching fire or red-hot cells) and blasts (explosive cells gone since
// the last look). No SDL: the window hands the result to the sound output.
#pragma once

#include <cstdint>
#include <vector>

#include "sandfall/audio.h"
#include "sandfall/engine.h"

namespace sandfall::app {

class Listener {
 public:
  /// Looks at the cells x0..x1, y0..y1 (inclusive, clipped to the world). `edits` changes
  /// whenever the player changed the world, so that erasing or undoing explosives is no blast.
  /// At most about `budget` cells are looked at; in a larger view every n-th one, counted n
  /// times.
  audio::Scene Listen(const World& world, int x0, int y0, int x1, int y1, uint64_t edits,
                      int64_t budget = 160000);
  /// Takes the explosives in view as they are now, after the player changed the world and
  /// before it steps on: the next Listen's blast counts only what went off since.
  void Rebase(const World& world, int x0, int y0, int x1, int y1, uint64_t edits,
              int64_t budget = 160000);
  /// Cells of explosives that went off since the previous Listen or Rebase (0 if none, or if
  /// the view or the world was changed in between).
  double blast() const { return blast_; }

 private:
  void Tables(const World& world);
  static bool Clip(const World& world, int& x0, int& y0, int& x1, int& y1);
  const MaterialTable* table_ = nullptr;
  std::vector<uint8_t> flags_;  // per material id: what it counts as
  int64_t explosive_ = -1;      // in view at the last look
  int view_[4] = {0, 0, 0, 0};
  uint64_t edits_ = 0;
  double blast_ = 0;
};

}  // namespace sandfall::app
