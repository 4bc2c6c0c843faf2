// The per-cell planes: what each cell holds beside its Cell, declared once, in SANDFALL_PLANES.
//
// A plane is an array laid out as the grid, border and all. A particle that moves takes every
// plane with it (CellRef::SwapWith, the one move of the step), and the world's layers (saves,
// undo, the hash) go over every plane of the list. So a new per-cell quantity is a descriptor
// here and a line in the list; the rules that give it meaning read it through the grid.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "sandfall/engine.h"
#include "tables.h"

namespace sandfall::detail {

/// Temperature, degrees C. Every cell has one, an empty cell the air's.
struct TemperaturePlane {
  using Value = float;
  static constexpr const char* kName = "temperature";
  static constexpr bool kSparse = false;
  /// Beyond the world's edge (never read as heat: the edge conducts nothing).
  static constexpr Value kBorder = 0.0f;
  /// A new particle's (painted, poured, or loaded from a save without this plane).
  static Value Fresh(const Tables& t, uint8_t material) { return t.props[material].temperature; }
  /// Why a value read back (a save, a snapshot) cannot be one, or "" if it can.
  static std::string Invalid(Value v) {
    if (v >= kMinTemperature && v <= kMaxTemperature) return "";
    return "temperature " + std::to_string(v) + ", outside -273 .. 9999 C";
  }
};

/// Electric charge: 0 for a cell carrying no pulse, else the steps since it was sparked, as of
/// the step whose parity it is stamped with (electricity.h). A charged particle takes its
/// pulse with it as it moves (a drop of salt water).
struct ChargePlane {
  using Value = uint32_t;
  static constexpr const char* kName = "charge";
  /// Zero in every cell of most worlds: a CellRef holds it only while Grid::charged says a cell
  /// may hold some, so a world with no electricity does not move it with every particle.
  static constexpr bool kSparse = true;
  static constexpr Value kBorder = 0;
  static Value Fresh(const Tables&, uint8_t) { return 0; }
  static std::string Invalid(Value v) {
    if (v == 0 || (v >> 9) == 1) return "";
    return "charge " + std::to_string(v) + ", not a pulse";
  }
};

/// Every per-cell plane: X(descriptor, member of Grid and CellRef).
#define SANDFALL_PLANES(X)                             \
  X(::sandfall::detail::TemperaturePlane, temperature) \
  X(::sandfall::detail::ChargePlane, charge)

/// One array laid out as the grid: `origin` is cell (0, 0), rows are the grid's stride apart.
template <class T>
struct PlaneStore {
  std::vector<T> storage;
  T* origin = nullptr;
  void Make(size_t size, std::ptrdiff_t origin_at, T border) {
    storage.assign(size, border);
    origin = storage.data() + origin_at;
  }
};

/// Exchanges two values of a plane, writing nothing when they are the same bit for bit, as most
/// are (two cells of air at the air's temperature). A column is updated by one thread on one
/// step and by another on the next (the stripes move), and each write takes its cache line over
/// to the writer's core: with two threads, rewriting equal temperatures cost `mix` a tenth of
/// its time.
template <class T>
[[gnu::always_inline]] inline void SwapValues(T* a, T* b) {
  static_assert(sizeof(T) == 4, "planes of 4-byte values");
  uint32_t x, y;
  std::memcpy(&x, a, sizeof x);
  std::memcpy(&y, b, sizeof y);
  if (x != y) {
    std::memcpy(a, &y, sizeof y);
    std::memcpy(b, &x, sizeof x);
  }
}

/// Where one cell is in every array laid out as the grid: its Cell, each plane (null for a
/// sparse plane the world has none of), and its moved flag.
struct CellRef {
  Cell* cell;
#define SANDFALL_PLANE_POINTER(Plane, member) Plane::Value* member;
  SANDFALL_PLANES(SANDFALL_PLANE_POINTER)
#undef SANDFALL_PLANE_POINTER
  uint8_t* moved;

  /// The cell `d` cells on (a row is the grid's stride).
  [[gnu::always_inline]] CellRef operator+(std::ptrdiff_t d) const {
    CellRef r = *this;
    r.cell += d;
#define SANDFALL_PLANE_ADVANCE(Plane, member) \
  if (!Plane::kSparse || r.member != nullptr) r.member += d;
    SANDFALL_PLANES(SANDFALL_PLANE_ADVANCE)
#undef SANDFALL_PLANE_ADVANCE
    r.moved += d;
    return r;
  }
  /// The one move of the step: exchanges this cell with the one `d` cells on, in every plane
  /// it holds (a sparse plane it does not hold is zero in both), and flags both as moved.
  [[gnu::always_inline]] void SwapWith(std::ptrdiff_t d) const {
    std::swap(cell[0], cell[d]);
#define SANDFALL_PLANE_SWAP(Plane, member) \
  if (!Plane::kSparse || member != nullptr) SwapValues(member, member + d);
    SANDFALL_PLANES(SANDFALL_PLANE_SWAP)
#undef SANDFALL_PLANE_SWAP
    moved[0] = moved[d] = 1;
  }
};

}  // namespace sandfall::detail
