// The random numbers of a cell's update: a stream keyed by (seed, step, cell).
#pragma once

#include <cstdint>

#include "mix.h"
#include "tables.h"

namespace sandfall::detail {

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

}  // namespace sandfall::detail
