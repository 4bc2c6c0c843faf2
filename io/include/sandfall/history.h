// Undo and redo: snapshots of the whole world, shared by the window, replays and the C API.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sandfall/engine.h"

namespace sandfall::io {

/// Snapshots of the world for undo and redo, compressed (zstd), within a memory bound.
class History {
 public:
  /// Keeps at most `max_steps` undo steps and `max_bytes` of compressed snapshots.
  explicit History(int max_steps = 100, size_t max_bytes = 256u << 20);
  /// Call before an edit: remembers the world as it is, and forgets what could be redone.
  void Push(const World& world);
  /// Puts the world back as it was before the last edit; false if there is none.
  bool Undo(World& world);
  /// Does again what was undone; false if there is nothing to redo.
  bool Redo(World& world);
  /// Forgets what could be redone (the world was put in another's place).
  void ForgetRedo() { redo_.clear(); }
  int UndoSteps() const { return static_cast<int>(undo_.size()); }
  int RedoSteps() const { return static_cast<int>(redo_.size()); }
  size_t Bytes() const;  ///< compressed snapshots held

 private:
  using Snapshots = std::vector<std::vector<uint8_t>>;
  std::vector<uint8_t> Snapshot(const World& world) const;
  void Load(World& world, const std::vector<uint8_t>& snapshot) const;
  void Trim();
  bool Move(World& world, Snapshots& from, Snapshots& to);

  int max_steps_;
  size_t max_bytes_;
  Snapshots undo_, redo_;
};

}  // namespace sandfall::io
