// Electricity's working parts: what a cell's charge value says, and the rules the sweep and
// the behaviours call (electricity.cpp).
//
// A conducting cell, once sparked, carries the pulse for kPulseLife steps and rests until
// kReady steps have passed since it was sparked: only then can it be sparked again. On the step
// after it was sparked it sparks every ready conducting cell of its eight neighbours, so a
// pulse runs one cell a step away from where it came from (the cells behind it rest) and stops
// at anything that does not conduct. Which cells a pulse reaches therefore depends only on the
// steps since each was sparked, never on the order cells are updated in.
#pragma once

#include <cstdint>

#include "step.h"

namespace sandfall::detail {

/// Steps a sparked cell counts as carrying the pulse (The Powder Toy's SPRK lives 4 frames).
inline constexpr int kPulseLife = 4;
/// Steps after a spark before the cell takes another (4 of pulse, 4 of rest): a battery feeds
/// a wire a pulse every kReady steps.
inline constexpr int kReady = 8;

// A charge value: 0, or kCharged | stamp | steps, where `steps` (bits 0-7) is the steps since
// the spark as of the last step whose parity is `stamp` (bit 8).
inline constexpr uint32_t kCharged = 1u << 9;
inline constexpr uint32_t kStamp = 1u << 8;

/// The steps since a charged value's spark, as of step `step` (before or after its own update
/// in that step).
inline int ChargeAge(uint32_t v, uint64_t step) {
  const uint32_t parity = (step & 1) != 0 ? kStamp : 0;
  return static_cast<int>(v & 0xFF) + ((v & kStamp) != parity ? 1 : 0);
}
/// Whether a cell with charge `v` can take a spark on step `step`.
inline bool ChargeReady(uint32_t v, uint64_t step) {
  return v == 0 || ChargeAge(v, step) >= kReady;
}
/// The value of a cell sparked on step `step`.
inline uint32_t Sparked(uint64_t step) {
  return kCharged | ((step & 1) != 0 ? kStamp : 0);
}

/// Sparks the neighbours of (x, y) that conduct and are ready, as a pulse in a cell of
/// `from` does (a battery's, a spark's, a cell's on the step after its own spark); lights
/// what burns beside it. Returns the sparks made.
int SparkAround(StepContext& c, int x, int y, uint8_t from);
/// The charge of cell (x, y) on this step, which holds charge: ages it, and on the step after
/// its spark passes the pulse on (SparkAround). Returns 1 while it still holds charge.
int UpdateCharge(StepContext& c, int x, int y);

}  // namespace sandfall::detail
