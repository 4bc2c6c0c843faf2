// Air: a coarse field of pressure and wind beside the grid, one air cell per 4x4 world cells,
// stepped once per simulation step; blocked air cells (walls, static solids) pass no air.
//
// The field is staggered: each air cell holds its pressure, and the wind through its right and
// bottom faces. Each step, in this order:
//  1. the wind through each open face speeds up down the pressure difference across it;
//  2. the wind is smoothed (towards its neighbours' mean) and carried along by itself;
//  3. each cell's pressure changes by what flows in minus what flows out (the wind's
//     divergence), what the wind carries (upwind), and smoothing with its neighbours; a face's
//     flux leaves one cell and enters the other, so a closed region keeps its air;
//  4. small losses: pressure and wind fade a little everywhere, fast in the outermost ring of
//     cells (the world's edge is open air; the ring soaks up what reaches it instead of
//     reflecting it), and what is below the still thresholds becomes exactly zero.
// Steps 1 and 3 together are a wave equation: a pressure pulse spreads as a ring at
// sqrt(kAirAccel * kAirCompress) air cells per step.
//
// Sleeping. A chunk of 16x16 air cells (one world chunk) is live while any of its values is
// not zero. A step updates the live chunks and their neighbours, and nothing else: everything
// a step reads lies within 3 air cells, and zero in gives exactly zero out, so the chunks
// skipped would have stayed exactly zero. Still air everywhere costs one test per step.
// Everything runs in a fixed order on one thread, so the result is the same bit for bit
// whatever the world's thread count, and whether chunks sleep or not.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "sandfall/engine.h"

namespace sandfall::detail {

/// Air cells along each side of an air chunk (one world chunk, 64 cells).
inline constexpr int kAirChunkSize = 16;

// Pressure is in "air units": 0 is the open air around the world; a gunpowder blast raises the
// air cells it fills by tens. Wind is in world cells per step.

/// Wind gained per step per unit of pressure difference across a face.
inline constexpr float kAirAccel = 0.1f;
/// Pressure gained per step per world cell per step of wind flowing in (net).
inline constexpr float kAirCompress = 1.2f;
/// Share of the gap to its four neighbours' mean a face's wind closes per step: takes the
/// checkerboard out of the wave and lets a jet spread a little.
inline constexpr float kAirWindSmooth = 0.1f;
/// Share of a pressure difference across an open face evened out per step (from each side).
inline constexpr float kAirPressureSmooth = 0.1f;
/// Air cells a wind of one world cell per step carries pressure and wind per step: a world cell
/// is a quarter of an air cell.
inline constexpr float kAirCarry = 1.0f / static_cast<float>(kAirCell);
/// Furthest the wind carries itself in one step, air cells: under one, so a step reads only
/// neighbouring cells (what sleeping relies on).
inline constexpr float kAirMaxCarry = 0.5f;
/// Share of a cell's pressure the wind through one face carries out per step, at most: the
/// wind's divergence already moves most of the air; this only lets a steady wind take a
/// pressure along, and four faces together never empty a cell.
inline constexpr float kAirMaxPressureCarry = 0.1f;
/// Share of its pressure a cell keeps per step (the rest leaks away unseen).
inline constexpr float kAirPressureKeep = 0.999f;
/// Share of its wind a face keeps per step.
inline constexpr float kAirWindKeep = 0.99f;
/// Share of pressure and wind a cell of the outermost ring keeps per step: the open air.
inline constexpr float kAirEdgeKeep = 0.8f;
/// Below these the air counts as still, exactly zero, and may sleep.
inline constexpr float kAirStillPressure = 0.01f;
inline constexpr float kAirStillWind = 0.005f;
/// The field's limits: a pressure beyond these is held there, wind too.
inline constexpr float kAirMaxPressure = 256.0f;
inline constexpr float kAirMaxWind = 16.0f;

/// Gains from the step's particles (Gain()) are added up as integers of this many per air unit
/// (or per world cell per step of wind): integer sums do not depend on the order of the adds,
/// so the threads' interleaving changes nothing.
inline constexpr float kAirGainScale = 1024.0f;
/// Share of the gap to its own wind a driven face (a fan's) closes per step.
inline constexpr float kAirDriveGrip = 0.5f;

/// The coarse air field of a world.
class Air {
 public:
  Air() = default;
  /// A still field for a world of `world_width` x `world_height` cells, nothing blocked.
  Air(int world_width, int world_height) { Resize(world_width, world_height); }
  /// Makes this such a field (sizes under 1 count as 1).
  void Resize(int world_width, int world_height);

  int Width() const { return w_; }   ///< air cells across
  int Height() const { return h_; }  ///< air cells down

  /// Pressure of air cell (ax, ay), air units; must be inside.
  float Pressure(int ax, int ay) const { return p_[Index(ax, ay)]; }
  /// Wind through the right (x) and bottom (y) face of air cell (ax, ay), world cells per step.
  float FaceWindX(int ax, int ay) const { return u_[Index(ax, ay)]; }
  float FaceWindY(int ax, int ay) const { return v_[Index(ax, ay)]; }
  /// Wind at the centre of air cell (ax, ay): the mean of its two faces along each axis.
  float WindX(int ax, int ay) const;
  float WindY(int ax, int ay) const;
  bool Blocked(int ax, int ay) const { return blocked_[Index(ax, ay)] != 0; }

  /// Blocks or opens air cell (ax, ay). A cell that becomes blocked loses its air.
  void SetBlocked(int ax, int ay, bool blocked);
  /// Adds `amount` to the pressure of air cell (ax, ay) (not blocked); clamped to the limits.
  void AddPressure(int ax, int ay, float amount);
  /// Adds a wind of (wx, wy) world cells per step to the faces around air cell (ax, ay):
  /// half of it to each face along each axis, only to open faces.
  void AddWind(int ax, int ay, float wx, float wy);
  /// Brings the wind through the open faces around air cell (ax, ay) up to (wx, wy) along each
  /// axis it names (not 0): a face blowing that way faster keeps its own, any other takes this.
  /// Blowing the same again adds nothing, so the overlapping dabs of a stroke leave its wind.
  void BlowUpTo(int ax, int ay, float wx, float wy);

  /// Has air cell (ax, ay) blow a wind of (wx, wy) world cells per step every step, from the next
  /// step on, until driven by (0, 0) (a fan's: set with the blocking, from the cells).
  void SetDrive(int ax, int ay, float wx, float wy);
  /// Adds pressure and wind to air cell (ax, ay) at the start of the next step: what the step's
  /// particles do to the air (blasts, hot gas). Safe from several threads at once.
  void Gain(int ax, int ay, float pressure, float wx, float wy);

  /// Adds the gains made since the last Step() or TakeGains() to the field now (the world does so
  /// at the end of its step, so that none wait between steps, unseen by saves and the hash).
  void TakeGains();
  /// Advances the field one step: applies the drives and gains, then the scheme above. With
  /// `sleep` false every chunk is updated: the same result.
  void Step(bool sleep = true);
  /// Empties the field: still air everywhere (blocked cells stay blocked).
  void Clear();

  /// Whether the air is still everywhere (every chunk asleep).
  bool Still() const { return live_count_ == 0; }
  /// Whether any chunk is live or holds a fan's drive: whether the next Step() updates anything.
  bool Active() const { return live_count_ != 0 || drive_count_ != 0; }
  /// Whether a chunk within `reach` chunks of air chunk (cx, cy) (itself too) is live or holds a
  /// fan's drive: with `reach` 2, whether the next Step() may read the chunk's blocking.
  bool ActiveNear(int cx, int cy, int reach) const;
  /// Air chunks the last Step() updated.
  int ChunksUpdated() const { return updated_; }
  int ChunksAcross() const { return cw_; }
  int ChunksDown() const { return ch_; }
  /// The strongest wind (along either axis) and |pressure| in air chunk (cx, cy) after the last
  /// Step(); 0 in a chunk that slept.
  float ChunkWind(int cx, int cy) const { return chunk_wind_[static_cast<size_t>(cy * cw_ + cx)]; }
  float ChunkPressure(int cx, int cy) const {
    return chunk_pressure_[static_cast<size_t>(cy * cw_ + cx)];
  }
  /// The largest |pressure| of air cell (ax, ay) and its four neighbours: what a blocked cell
  /// (which holds no air) is pressed by.
  float PressureAround(int ax, int ay) const;

  /// The three fields of the state, each a layer of the world (saves, undo): their names, and
  /// where their values lie (cell (0, 0); rows Stride() values apart).
  static constexpr const char* kFieldNames[3] = {"air_pressure", "air_wind_x", "air_wind_y"};
  const float* FieldOrigin(int field) const { return Field(field).data() + Index(0, 0); }
  int Stride() const { return stride_; }
  /// Replaces field `field` with Width() * Height() values row by row; "" if it could, else what
  /// is wrong with them (and nothing changed). Values are clamped and settled as Restore() does.
  std::string RestoreField(int field, std::span<const float> values);
  /// Stills one field: every value 0.
  void ResetField(int field);

  /// The state, for saves, snapshots and the hash: pressure, then wind x, then wind y, each
  /// Width() * Height() values row by row. Blocking is not state: it follows the cells.
  std::vector<float> State() const;
  /// Replaces the state with one from State() (3 * Width() * Height() values; false otherwise).
  /// Values are clamped to the limits and the still thresholds applied.
  bool Restore(std::span<const float> state);

 private:
  /// Sets each open face around air cell (ax, ay) to change(its wind, wx or wy along its axis).
  template <typename Change>
  void ChangeFaces(int ax, int ay, float wx, float wy, Change change);
  size_t Index(int ax, int ay) const {
    return static_cast<size_t>(ay + 1) * static_cast<size_t>(stride_) + static_cast<size_t>(ax + 1);
  }
  const std::vector<float>& Field(int f) const { return f == 0 ? p_ : f == 1 ? u_ : v_; }
  std::vector<float>& Field(int f) { return f == 0 ? p_ : f == 1 ? u_ : v_; }
  void WakeAll();
  bool FaceOpenX(size_t i) const { return (blocked_[i] | blocked_[i + 1]) == 0; }
  bool FaceOpenY(size_t i) const { return (blocked_[i] | blocked_[i + stride_]) == 0; }
  void Wake(int ax, int ay);
  void PushWind(int cx, int cy);
  void SmoothAndCarryWind(int cx, int cy);
  void MovePressure(int cx, int cy);
  bool Settle(int cx, int cy);
  void ApplyDrivesAndGains(bool drives, bool gains);

  int w_ = 0, h_ = 0, stride_ = 0;   // air cells; the arrays have a ring of blocked cells
  int cw_ = 0, ch_ = 0;              // air chunks
  std::vector<float> p_, u_, v_;     // pressure; wind through the right and bottom faces
  std::vector<float> p2_, u2_, v2_;  // the next values, where a pass reads its neighbours
  std::vector<uint8_t> blocked_;
  std::vector<uint8_t> live_, awake_;  // per chunk: has a value not zero; updated this step
  std::vector<float> chunk_wind_, chunk_pressure_;  // per chunk, after the last step
  int live_count_ = 0, updated_ = 0;
  // Fans' drives by cell, and how many cells of each chunk are driven.
  std::vector<float> drive_x_, drive_y_;
  std::vector<int> drives_;
  int drive_count_ = 0;
  // Gains by cell (pressure, wind x, wind y), in 1 / kAirGainScale; per chunk: any gain.
  std::vector<std::atomic<int32_t>> gain_;
  std::vector<std::atomic<uint8_t>> gained_;
  std::atomic<uint8_t> any_gain_{0};
};

}  // namespace sandfall::detail
