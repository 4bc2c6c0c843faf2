// A set of cell indices for the floods of the bodies' step: open addressing in one flat array,
// emptied in constant time, kept from flood to flood so that a step allocates nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sandfall::bodies {

/// The cells a flood has reached. A flood that finds a piece held gives up after reaching up to
/// the most cells a body may have, and a world where something burns beside a held structure
/// floods it again every step, so this is on the step's path: a node-based set costs an
/// allocation and a cache miss a cell. Slots hold the generation they were filled in, so
/// `Clear` only moves the generation on.
class CellSet {
 public:
  /// Adds `cell` (not negative); whether it was not there yet.
  bool Insert(std::ptrdiff_t cell) {
    if (2 * (count_ + 1) > slots_.size()) Grow();
    for (size_t k = Home(cell);; k = (k + 1) & mask_) {
      Slot& s = slots_[k];
      if (s.generation != generation_) {
        s = {cell, generation_};
        ++count_;
        return true;
      }
      if (s.cell == cell) return false;
    }
  }
  bool Contains(std::ptrdiff_t cell) const {
    if (count_ == 0) return false;
    for (size_t k = Home(cell);; k = (k + 1) & mask_) {
      const Slot& s = slots_[k];
      if (s.generation != generation_) return false;
      if (s.cell == cell) return true;
    }
  }
  template <typename Cells>
  void InsertAll(const Cells& cells) {
    for (const std::ptrdiff_t c : cells) Insert(c);
  }
  void Clear() {
    count_ = 0;
    if (++generation_ == 0) {  // after 2^32 clears: no slot may look filled by chance
      for (Slot& s : slots_) s.generation = 0;
      generation_ = 1;
    }
  }
  size_t size() const { return count_; }

 private:
  struct Slot {
    std::ptrdiff_t cell = 0;
    uint32_t generation = 0;  // filled when it equals the set's
  };

  size_t Home(std::ptrdiff_t cell) const {
    // Fibonacci hashing: neighbouring cells land far apart.
    return static_cast<size_t>((static_cast<uint64_t>(cell) * 0x9E3779B97F4A7C15ULL) >> shift_);
  }
  void Grow() {
    std::vector<Slot> old;
    old.swap(slots_);
    const uint32_t was = generation_;
    const size_t size = old.empty() ? 1024 : 2 * old.size();
    slots_.assign(size, Slot{});
    mask_ = size - 1;
    shift_ = 64;
    for (size_t n = size; n > 1; n >>= 1) --shift_;
    generation_ = 1;
    count_ = 0;
    for (const Slot& s : old)
      if (s.generation == was) Insert(s.cell);
  }

  std::vector<Slot> slots_;
  size_t mask_ = 0;
  int shift_ = 64;
  uint32_t generation_ = 1;
  size_t count_ = 0;
};

}  // namespace sandfall::bodies
