// A grain in flight: how a powder grain thrown by a blast keeps its velocity in its own cell.
#pragma once

#include <algorithm>

#include "sandfall/engine.h"

namespace sandfall::detail {

/// A grain thrown into flight (by a blast) keeps its velocity in its cell: see `Cell::timer`.
/// Velocities are in quarter cells per step, and at most kMaxFlight on either axis.
inline constexpr int kMaxFlight = 24;
/// Whether a powder grain (not burning) is in flight.
inline bool Flying(const Cell& grain) {
  return grain.timer != 0 && !grain.Burning();
}
inline int FlightVx(const Cell& grain) {
  return grain.Speed() - 32;
}
inline int FlightVy(const Cell& grain) {
  return static_cast<int>(grain.timer) - 128;
}
/// Throws the grain with velocity (vx, vy), clamped to kMaxFlight.
inline void Launch(Cell& grain, int vx, int vy) {
  grain.timer = static_cast<uint8_t>(std::clamp(vy, -kMaxFlight, kMaxFlight) + 128);
  grain.SetSpeed(std::clamp(vx, -kMaxFlight, kMaxFlight) + 32);
}
/// Ends a flight: an ordinary grain again, falling (or rolling, once it lands) at `speed`.
inline void Ground(Cell& grain, int speed) {
  grain.timer = 0;
  grain.SetSpeed(speed);
}

}  // namespace sandfall::detail
