// sandfall engine: the one public header. A World of cells, its materials and its step.
//
// Units: lengths in cells, time in steps (60 steps = 1 s of game time), densities in kg/m^3
// (empty cells hold air at 1.2), temperatures in degrees Celsius, chances are probabilities
// per step in [0, 1].
//
// [SECTION] Limits
// [SECTION] Cells
// [SECTION] Materials
// [SECTION] World
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sandfall {

//-----------------------------------------------------------------------------
// [SECTION] Limits
//-----------------------------------------------------------------------------

inline constexpr int kMaxWorldSide = 8192;         ///< largest width or height, cells
inline constexpr int kChunkSize = 64;              ///< side of a chunk, cells
inline constexpr int kMaxReach = 16;               ///< furthest a particle moves in one step, cells
inline constexpr int kMaxMaterials = 255;          ///< ids 0..254; 255 marks the world's edge
inline constexpr uint8_t kEdge = 255;              ///< material id read beyond the world's edge
inline constexpr float kMinTemperature = -273.0f;  ///< coldest a cell can be, degrees C
inline constexpr float kMaxTemperature = 9999.0f;  ///< hottest a cell can be, degrees C
inline constexpr float kNoTemperature = 1e9f;      ///< "never" for the temperature thresholds
inline constexpr float kNoPressure = 1e9f;         ///< "never" for breaks_above, air units
inline constexpr int kAirCell = 4;                 ///< world cells along each side of an air cell
/// Most rigid bodies a world lets loose, from its static pieces and the body brush
/// (docs/bodies.md): every awake body costs Box2D its contacts with the others at each step, so the
/// cost of n of them grows faster than n; a world painted full of pieces would else hold thousands.
/// Past it a piece stays where it is, static. (A body that breaks may still come apart into
/// several.)
inline constexpr int kMaxBodies = 64;
inline constexpr int kMaxBodyCells = 8192;  ///< most cells of one rigid body; a bigger piece stays
inline constexpr int kMaxBodySide = 1024;   ///< widest and tallest a rigid body is, cells

//-----------------------------------------------------------------------------
// [SECTION] Cells
//-----------------------------------------------------------------------------

/// How a material moves. Chosen by data, never by a material's name.
enum class Kind : uint8_t {
  kEmpty,   ///< air: anything may move into it
  kStatic,  ///< never moves (wall, wood, concrete)
  kPowder,  ///< falls, slides to a free diagonal, piles (sand, stone)
  kLiquid,  ///< falls, slides, spreads sideways (water, oil, cement)
  kGas,     ///< rises and drifts (smoke, steam)
  kFire,    ///< rises and flickers, short-lived, ignites what burns
};

/// One grid cell: 4 bytes, the state that the step and the renderer read.
struct Cell {
  uint8_t material = 0;  ///< 1 B: id into the material table; 0 is empty
  uint8_t shade = 0;     ///< 1 B: per-particle colour variant 0..255, fixed when created
  uint8_t timer = 0;     ///< 1 B: per-kind counter, see kTimer* below
  uint8_t state = 0;     ///< 1 B: kBurning | kRight | speed << kSpeedShift

  static constexpr uint8_t kBurning = 1 << 0;  ///< on fire; `timer` counts burn ticks left
  static constexpr uint8_t kRight = 1 << 1;  ///< last sideways direction (liquids, gases, rolling)
  static constexpr int kSpeedShift = 2;      ///< speed: 0..63 quarter cells per step
  static constexpr uint8_t kSpeedMask = 0xFC;

  /// Speed of the particle in quarter cells per step (falling, or rolling once landed).
  int Speed() const { return state >> kSpeedShift; }
  void SetSpeed(int quarters) {
    state = static_cast<uint8_t>((state & ~kSpeedMask) | (quarters << kSpeedShift));
  }
  bool Burning() const { return (state & kBurning) != 0; }
  bool Right() const { return (state & kRight) != 0; }

  bool operator==(const Cell&) const = default;
};
static_assert(sizeof(Cell) == 4, "the hot cell stays at 4 bytes");

// What `Cell::timer` means, by kind:
//  - liquid: steps since the particle last fell (saturating); it spreads sideways while this is
//    under the material's settle time and sets (cement) once it reaches cure_time.
//  - gas, fire: life ticks left; at zero the particle becomes its decay product.
//  - any burning particle: burn ticks left; at zero it becomes its burn product.
//  - source: the id of the material it pours (0 until something touches it).
//  - fan: the way it blows, eighths of a turn clockwise from up (0..7), set when painted.
//  - powder, not burning: 0, or a grain thrown into flight (by a blast): then `timer` is its
//    vertical velocity + 128 and its speed bits its horizontal velocity + 32, both in quarter
//    cells per step, up negative, left negative.

//-----------------------------------------------------------------------------
// [SECTION] Materials
//-----------------------------------------------------------------------------

/// A material as written in the materials file; MaterialTable compiles a list of them.
struct MaterialDef {
  std::string name;         ///< lower-case identifier, unique: "sand"
  std::string description;  ///< one line for the palette tooltip
  uint32_t color = 0;       ///< 0xRRGGBB: exact colour in scene PNGs, base colour in renders
  Kind kind = Kind::kStatic;
  float density = 1000.0f;      ///< kg/m^3; heavier sinks through lighter fluids (air is 1.2)
  float shade = 0.1f;           ///< 0..1: brightness spread between particles in renders
  float glow = 0.0f;            ///< 0..1: light emitted in renders (fire, embers)
  float terminal_speed = 0.0f;  ///< cells/step a falling particle reaches (powder, liquid)
  int dispersion = 0;           ///< cells/step a liquid spreads or a gas drifts sideways
  float viscosity = 0.0f;       ///< 0..1: chance per step a liquid holds still; resists sinking
  float friction = 1.0f;        ///< 0..1: share of rough grains; piles are steeper with more
  int settle_time = 30;         ///< steps a liquid keeps spreading after it last fell
  float flammability = 0.0f;    ///< 0..1: chance per step per burning neighbour to catch fire
  int burn_time_min = 0;        ///< steps a burning particle burns, at least
  int burn_time_max = 0;        ///< ... and at most
  float flames = 0.5f;          ///< 0..1: chance per step a burning particle throws a flame
  std::string burns_into;       ///< what a burnt-out particle becomes ("" = empty)
  float burn_yield =
      1.0f;          ///< 0..1: share of burnt-out particles left as burns_into; the rest flare
  int life_min = 0;  ///< steps a gas or fire particle lives (0 = forever)
  int life_max = 0;  ///< ... at most
  std::string decays_into;   ///< what it becomes at the end of its life ("" = empty)
  float decay_yield = 1.0f;  ///< 0..1: share of expiring particles that become decays_into
  int cure_time = 0;         ///< steps at rest before a liquid sets (0 = never)
  std::string cures_into;    ///< what it sets into
  std::string behavior;      ///< a named behaviour in code: "", "source", "drain", "explode"
  float rate = 0.5f;         ///< 0..1: chance per step per free neighbour a source pours
  int blast_radius = 0;      ///< explode: cells the blast reaches, 1..10

  // Heat. A particle's heat is heat_capacity x temperature; neighbours exchange heat at a rate
  // set by both conductivities, so a closed world keeps its total heat.
  float temperature = 22.0f;       ///< of a new particle (empty: the air's)
  float conductivity = 0.2f;       ///< 0..1: share of a temperature difference evened out per step
  float heat_capacity = 1.0f;      ///< heat per degree, relative (water 4)
  bool holds_temperature = false;  ///< keeps `temperature` whatever touches it (heater, cooler)
  /// 0..1: share of its difference from `temperature` lost to (or drawn from) the world outside
  /// per step; the air's stands for the convection the grid does not model.
  float ambient_rate = 0.0f;
  // Phase changes, with hysteresis and latent heat: at or above hot_at + hot_latent the
  // particle becomes hot_into, hot_latent degrees cooler (the heat it took to change); at or
  // below cold_at - cold_latent it becomes cold_into, cold_latent degrees warmer.
  float hot_at = kNoTemperature;
  float hot_latent = 0.0f;
  std::string hot_into;
  std::string hot_emits;  ///< also put into a free neighbour, if there is one
  float cold_at = -kNoTemperature;
  float cold_latent = 0.0f;
  std::string cold_into;
  float ignites_at = kNoTemperature;  ///< a flammable particle this hot catches fire by itself
  float burn_temperature = 0.0f;      ///< the hottest its own burning makes it
  /// Heat one cell gives off while it burns (heat_capacity x degrees C), spread over its burn
  /// time; 0 = heat_capacity x burn_temperature
  float burn_heat = 0.0f;
  /// 0..1: chance per step that it puts out a flame or a burning solid or powder beside it,
  /// taking the heat it takes to boil from it (water)
  float quenches = 0.0f;

  // Air (docs/air.md). Pressure is in air units (0 the open air; a blast makes tens), wind in
  // cells per step. Static materials block the air, but for fans.
  float wind_drift = 0.0f;  ///< 0..1: share of the wind a loose particle takes (smoke 1, sand 0.05)
  float surface_wind = 0.0f;  ///< 0..1: liquid: share of the wind over it its surface goes with
  float flight_drag = 0.0f;  ///< 0..1: powder in flight: share of its gap to the wind closed a step
  float breaks_above = kNoPressure;  ///< a static particle pressed this hard becomes breaks_into
  std::string breaks_into;           ///< what it breaks into ("" = empty)
  float fan_speed = 0.0f;       ///< fan: wind it blows in the direction painted, cells per step
  float hot_pressure = 0.0f;    ///< gas or fire: pressure given per step per 100 C above the air's
  float blast_pressure = 0.0f;  ///< explode: pressure each exploding particle gives its air
  // Rigid bodies (docs/bodies.md).
  bool rigid = false;          ///< a static solid whose loose pieces fall as rigid bodies
  bool anchored = false;       ///< holds up the rigid pieces it touches (a wall)
  std::string crumbles_into;   ///< a rigid piece too small to be a body becomes this ("" = a body)
  float shatter_speed = 0.0f;  ///< cells/step: a body of it breaks on a harder impact (0 = never)
  // Electricity (docs/electricity.md): a pulse beside a conductor passes into it.
  float conducts = 0.0f;      ///< 0..1: chance a pulse beside it passes into it (copper 1)
  float spark_heat = 0.0f;    ///< degrees C each pulse it carries adds to it
  float powered_glow = 0.0f;  ///< 0..1: light given off in renders while it holds charge (lamp)
  std::string no_spark_from;  ///< takes no pulse from this material (one half of a diode)
  std::string toggled_by;     ///< a pulse from this material turns it into toggles_into
  std::string toggles_into;   ///< (a switch: off into on, or on into off)
};

/// A pairwise reaction: when a cell of `a` touches a cell of `b`, each step, with `chance`,
/// `a` becomes `a_into` and `b` becomes `b_into`. A burning cell counts as `fire`; if it
/// would be replaced as fire, its flame goes out instead. An `at_rest` reaction happens only
/// to a powder `a` that cannot move: sand sinks through water and soaks where it settles.
struct ReactionDef {
  std::string a, b;            ///< the two materials; checked by each cell of `a`
  std::string a_into, b_into;  ///< their products ("" = unchanged)
  float chance = 1.0f;         ///< 0..1 per step per touching pair
  float b_into_chance = 1.0f;  ///< 0..1: share of the reactions that change b (3 grains a cell)
  float min_temperature = -kNoTemperature;  ///< only when a's cell is at least this hot
  float max_temperature = kNoTemperature;   ///< ... and at most this hot
  bool at_rest = false;  ///< only when `a`, a powder, comes to rest; the two still pass
};

/// A bad material list: which entry, which key, and what is wrong with it.
class MaterialError : public std::runtime_error {
 public:
  enum class Where { kMaterial, kReaction, kTable };
  MaterialError(Where where, int index, std::string key, const std::string& message)
      : std::runtime_error(message), where(where), index(index), key(std::move(key)) {}
  Where where;      ///< a material, a reaction, or the table as a whole
  int index;        ///< position of the entry in its list, from 0
  std::string key;  ///< the offending field, e.g. "density"
};

namespace detail {
struct Tables;
}

/// The compiled, read-only material table. The step reads dense per-id arrays, never names.
class MaterialTable {
 public:
  /// Checks `materials` and `reactions` and compiles them; throws MaterialError.
  /// The first material must be "empty" of kind empty.
  MaterialTable(std::vector<MaterialDef> materials, std::vector<ReactionDef> reactions);
  ~MaterialTable();
  MaterialTable(const MaterialTable&) = delete;
  MaterialTable& operator=(const MaterialTable&) = delete;

  int Size() const { return static_cast<int>(defs_.size()); }  ///< number of materials
  const MaterialDef& Def(int id) const { return defs_[static_cast<size_t>(id)]; }
  std::span<const MaterialDef> Defs() const { return defs_; }
  std::span<const ReactionDef> Reactions() const { return reactions_; }
  int Find(std::string_view name) const;  ///< id of a material, or -1
  int FindColor(uint32_t rgb) const;      ///< id whose scene colour is rgb, or -1
  const detail::Tables& tables() const { return *tables_; }  ///< for the engine's step

 private:
  std::vector<MaterialDef> defs_;
  std::vector<ReactionDef> reactions_;
  std::unique_ptr<detail::Tables> tables_;
};

//-----------------------------------------------------------------------------
// [SECTION] World
//-----------------------------------------------------------------------------

/// Options of a World; start from DefaultWorldDef() and change what you need.
struct WorldDef {
  int width = 600;    ///< cells, 1..8192
  int height = 600;   ///< cells, 1..8192
  uint64_t seed = 1;  ///< the same seed, scene and step count give the same world
  int threads = 1;    ///< threads that share a step; 0 = one per core. Never changes results
  bool sleep = true;  ///< skip chunks where nothing can change. Never changes results
  /// Do the commonest updates (a plain grain or drop falling, sinking or at rest, a block of
  /// cells whose heat is even) in the sweep's row loops rather than through each cell's rule.
  /// Never changes results: off, every particle goes through its rule (a check, and a way to
  /// see what the fast paths save).
  bool fast_paths = true;
  /// Loose pieces of rigid materials fall as rigid bodies (docs/bodies.md). Off, rigid solids
  /// stay where they are, as any static cell.
  bool bodies = true;
  std::shared_ptr<const MaterialTable> materials;  ///< required
};

/// The defaults: a 600x600 world, seed 1, one thread, sleeping chunks, fast paths, no materials
/// set.
WorldDef DefaultWorldDef();

/// What a layer is, without its contents.
struct LayerInfo {
  std::string_view name;
  int element_bytes;  ///< as LayerView's
  int scale;          ///< as LayerView's
};

/// The layers a World made with `def` has, in the order World::Layers() gives them.
std::vector<LayerInfo> WorldLayers(const WorldDef& def);

/// A read-only view of the temperatures, laid out as the cells.
struct TemperatureView {
  const float* origin;
  int width, height, stride;
  float At(int x, int y) const { return origin[y * stride + x]; }
  std::span<const float> Row(int y) const {
    return {origin + y * stride, static_cast<size_t>(width)};
  }
};

/// A read-only view of the cells, row by row; row 0 is the top.
struct CellView {
  const Cell* origin;  ///< cell (0, 0)
  int width, height;   ///< cells
  int stride;          ///< cells from one row to the next
  const Cell& At(int x, int y) const { return origin[y * stride + x]; }
  std::span<const Cell> Row(int y) const {
    return {origin + y * stride, static_cast<size_t>(width)};
  }
};

/// One layer of a world's state, as bytes: its cells, a per-cell plane (temperature) or a
/// coarse field. Saves, undo and the hash go over every layer, so what the engine adds to a cell
/// is saved, undone and hashed with it.
struct LayerView {
  std::string_view name;  ///< "cells", "temperature"
  int element_bytes;  ///< bytes of one element: a Cell's four in order, or a little-endian value
  int scale;          ///< cells along each side of one element: 1 for a per-cell plane
  int width, height;  ///< elements across and down
  const uint8_t* origin;  ///< element (0, 0)
  std::ptrdiff_t stride;  ///< bytes from one row to the next
  std::span<const uint8_t> Row(int y) const {
    return {origin + y * stride, static_cast<size_t>(width) * static_cast<size_t>(element_bytes)};
  }
};

/// The air over one place: the coarse air field has one air cell per kAirCell x kAirCell cells.
struct AirSample {
  float pressure = 0.0f;  ///< air units: 0 is the open air, a blast makes tens, -256..256
  float wind_x = 0.0f;    ///< cells per step, rightward positive
  float wind_y = 0.0f;    ///< cells per step, downward positive
  bool blocked = false;   ///< a wall or other static solid there passes no air
};

/// How painting lays a material down.
struct Brush {
  int radius = 4;        ///< cells; 0 paints a single cell
  bool square = false;   ///< a square of side 2 * radius + 1 instead of a disc
  float density = 1.0f;  ///< 0..1: share of the cells painted, so a stroke of sand is poured
  int only_over = -1;    ///< paint only over cells of this material (0: only over empty); -1 any
  int direction = 0;     ///< a fan's: the way it blows, eighths of a turn clockwise from up (0..7)
  /// With a rigid material (wood, ice, ...): what is painted until the next step (one stroke) is
  /// laid down whole, whatever the density, and is one loose piece, a rigid body of its own (each
  /// 4-connected part of it one), not joined to what it touches. A stroke that does not fit in a
  /// body (kMaxBodyCells cells, kMaxBodySide a side), or a part past kMaxBodies, stays where it was
  /// painted, static (StepStats::bodies_refused). Without WorldDef::bodies, or with a material
  /// that is not rigid, it paints as usual.
  bool body = false;
};

/// One cell of a rigid body: its place in the body and where it is in the grid now.
struct BodyCell {
  int32_t local_x = 0, local_y = 0;  ///< cells from the body's origin, in the body's frame, >= 0
  int32_t x = 0, y = 0;              ///< the grid cell it is in
  bool operator==(const BodyCell&) const = default;
};

/// A rigid body (docs/bodies.md): how it lies, how it moves, and its cells. Its cells are ordinary
/// cells of the grid (Cells(), the planes); this is what the bodies add to them.
struct BodyInfo {
  float x = 0.0f, y = 0.0f;    ///< its origin in the grid (the corner of local cell (0, 0)), cells
  float angle = 0.0f;          ///< radians, clockwise on the screen
  float vx = 0.0f, vy = 0.0f;  ///< its centre of mass's velocity, cells per step, down positive
  float spin = 0.0f;           ///< radians per step, clockwise positive
  bool awake = true;           ///< false once it has come to rest (it then costs nothing)
  std::vector<BodyCell> cells;
  bool operator==(const BodyInfo&) const = default;
};

/// What the last Step() did, for HUDs and benchmarks.
struct StepStats {
  int chunks_awake = 0;       ///< chunks that were updated
  int64_t cells_visited = 0;  ///< cells inside the updated rectangles
  int air_chunks_awake = 0;   ///< chunks of the air field that were updated (64x64 cells each)
  int64_t charges = 0;        ///< cells that held electric charge (batteries too), and sparks made
  /// Pieces the body brush painted before the step that stayed static: a stroke too big for a
  /// body, or parts past kMaxBodies.
  int bodies_refused = 0;
};

/// What a cell's electric charge is doing (docs/electricity.md).
enum class Charge : uint8_t {
  kNone,     ///< carries nothing: a conductor here takes the next pulse that comes by
  kPulse,    ///< carries a pulse (the first steps after it was sparked)
  kResting,  ///< rests after a pulse: takes none until it is ready again
};

/// A rectangular grid of cells and the rules that move them. Edges behave as walls.
class World {
 public:
  /// Creates an empty world; throws std::invalid_argument on a bad size or missing table.
  explicit World(const WorldDef& def);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  int Width() const;           ///< cells
  int Height() const;          ///< cells
  uint64_t Seed() const;       ///< the seed this world was made with
  uint64_t StepCount() const;  ///< steps taken since creation
  const MaterialTable& Materials() const;
  const std::shared_ptr<const MaterialTable>& MaterialsPtr() const;
  /// The threads the world steps on (WorldDef::threads; the calling thread counts).
  int Threads() const;
  /// Runs task(0) .. task(count - 1) on the world's threads and returns when all are done: for
  /// work that reads the world between its steps, as drawing it does. Never while it steps, and
  /// from one thread at a time.
  void RunOnThreads(int count, const std::function<void(int)>& task) const;

  /// Advances the world by one step (1/60 s of game time).
  void Step();
  /// Advances the world by `steps` steps.
  void Step(int steps);

  CellView Cells() const;              ///< all cells, read-only
  const Cell& At(int x, int y) const;  ///< one cell; (x, y) must be inside
  bool Inside(int x, int y) const;     ///< whether (x, y) is a cell of the world
  /// Puts a fresh particle of `material` at (x, y), replacing what was there; outside is ignored.
  void Set(int x, int y, int material);
  /// Writes a cell exactly as given (loading saves); outside is ignored.
  void SetCell(int x, int y, Cell cell);
  /// Paints one dab of `brush` around (cx, cy) with `material` (0 erases). Returns the number
  /// of cells changed.
  int64_t Paint(int cx, int cy, int material, const Brush& brush);
  /// Paints the stroke swept by the brush from (x0, y0) to (x1, y1): a fast drag leaves a
  /// continuous line. Returns the number of cells changed.
  int64_t PaintLine(int x0, int y0, int x1, int y1, int material, const Brush& brush);
  /// Fills the rectangle between two corners (inclusive) with `material`, at the brush's
  /// density and over what it allows. Returns the number of cells changed.
  int64_t PaintRect(int x0, int y0, int x1, int y1, int material, const Brush& brush);
  /// Flood fill: the 4-connected region of cells of the same material as (x, y) becomes
  /// `material`. Returns the number of cells changed.
  int64_t Fill(int x, int y, int material);
  /// Empties every cell (the air at its initial temperature).
  void Clear();

  /// The electric charge of cell (x, y); (x, y) must be inside.
  Charge ChargeAt(int x, int y) const;
  /// Sparks every conductor in one dab of `brush` around (cx, cy) that is ready for a pulse (a
  /// spark brush). Returns the number of cells sparked.
  int64_t Spark(int cx, int cy, const Brush& brush);

  TemperatureView Temperatures() const;   ///< all temperatures, degrees C
  float Temperature(int x, int y) const;  ///< one cell's; (x, y) must be inside
  /// The temperature one cell is at, as a thermometer reads it: Temperature, except inside the
  /// latent band of a change of phase (docs/materials.md), where it is the change's own (ice
  /// that is melting reads 0 C, water that is boiling 100 C). (x, y) must be inside.
  float SensedTemperature(int x, int y) const;
  /// Sets one cell's temperature (clamped to kMinTemperature..kMaxTemperature).
  void SetTemperature(int x, int y, float celsius);
  /// Adds `degrees` (negative cools) to the cells of one dab of `brush` around (cx, cy).
  /// Returns the number of cells changed.
  int64_t Heat(int cx, int cy, float degrees, const Brush& brush);
  /// Replaces every temperature, row by row (Width() * Height() of them).
  void RestoreTemperatures(std::span<const float> celsius);
  /// Sum over the cells of heat capacity x temperature (degrees C).
  double TotalHeat() const;
  /// Replaces every cell, row by row from the top (Width() * Height() of them), as in a
  /// snapshot; throws std::invalid_argument on a wrong count or an unknown material.
  void Restore(std::span<const Cell> cells);
  /// The same, and the counters a saved world continues from: its step count and its edits.
  void Restore(std::span<const Cell> cells, uint64_t step, uint64_t edits);
  /// Every layer of the world's state, the cells first.
  std::vector<LayerView> Layers() const;
  /// Replaces the layer `name` with `bytes`, its rows one after another as LayerView::Row gives
  /// them; throws std::invalid_argument on an unknown name, a wrong size or a value the layer
  /// cannot hold (an unknown material, a temperature out of range), naming the element.
  void RestoreLayer(std::string_view name, std::span<const uint8_t> bytes);
  /// Gives layer `name` the values a new world would have under its cells: each cell's plane
  /// as a new particle of its material has it (its own temperature). For saves that lack it.
  void ResetLayer(std::string_view name);
  /// The rigid bodies, in the order the step moves them (none without WorldDef::bodies).
  std::vector<BodyInfo> Bodies() const;
  /// Replaces the bodies (after Restore or RestoreLayer, which drop them, when loading a save or an
  /// undo step); throws std::invalid_argument on a cell outside the world, in two bodies or twice,
  /// of a material that is not rigid, or a body with no cells, naming the body. Without
  /// WorldDef::bodies the cells stay as static cells.
  void RestoreBodies(std::span<const BodyInfo> bodies);
  /// Edits made so far (painting, setting cells): they key the edits' random numbers.
  uint64_t Edits() const;

  /// The air over cell (x, y); (x, y) must be inside.
  AirSample AirAt(int x, int y) const;
  /// Whether the air is still everywhere (it then costs nothing per step).
  bool AirStill() const;
  /// Blows a wind of (wind_x, wind_y) cells per step into the air over the cells within
  /// `radius` of (cx, cy) (a wind brush): the wind there along each axis is brought up to it (a
  /// stronger one the same way is kept), so blowing the same again adds nothing; walls take none.
  /// Returns the air cells blown.
  int Blow(int cx, int cy, float wind_x, float wind_y, int radius);

  /// 64-bit hash of every layer and the world size; equal worlds hash equal.
  uint64_t Hash() const;
  /// Cells of each material, indexed by id.
  std::vector<int64_t> Counts() const;
  /// Cells that are not empty.
  int64_t Particles() const;
  /// Bytes the world holds: cells, their border, chunk bookkeeping and per-step scratch.
  size_t MemoryBytes() const;
  const StepStats& LastStepStats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sandfall
