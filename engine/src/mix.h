// Mix64: SplitMix64's finalizer (Steele, Lea and Flood 2014), the one bit mixer behind every
// random stream of the engine (a cell's update, a step's draws, a body's cracks).
#pragma once

#include <cstdint>

namespace sandfall::detail {

inline uint64_t Mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace sandfall::detail
