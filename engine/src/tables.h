// Compiled material tables: what the step reads per cell, as dense arrays indexed by id.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "behaviors.h"
#include "sandfall/engine.h"

namespace sandfall::detail {

/// A chance as a threshold on 16 random bits: an event happens when bits < chance.
using Chance = uint32_t;
inline constexpr Chance kAlways = 65536;
inline constexpr Chance kNever = 0;
inline Chance ToChance(float p) {
  if (p <= 0.0f) return kNever;
  if (p >= 1.0f) return kAlways;
  return static_cast<Chance>(p * 65536.0f + 0.5f);
}

/// Gravity: quarter cells per step added to a falling particle's speed each step.
inline constexpr int kGravity = 1;
/// Chance per step that a liquid at rest for its cure time sets: a puddle sets in patches over a
/// second or two, not all at once.
inline constexpr float kCureChance = 0.02f;
/// Chance per step that a burning particle with no air beside it goes out.
inline constexpr float kSmother = 0.2f;

/// Chance per step that a grain with a free diagonal slides into it: grains leave a slope one
/// by one rather than in rows.
inline constexpr float kPowderSlide = 0.7f;

/// What a material does to the air field's cells it lies in.
enum class AirRole : uint8_t {
  kPasses,  // lets the air through (everything loose; but an air cell full of liquid is blocked)
  kBlocks,  // static: an air cell with any of it passes no air (unless a fan is in it too)
  kFan,     // static, but lets the air through and drives it
};

/// The least heat flow a pair of cells exchanges, degrees C: below it their temperatures count
/// as even, so a world whose temperatures have settled sleeps.
inline constexpr float kHeatQuantum = 0.01f;

/// The compiled form of one material (about 100 bytes). Times over 255 steps are kept in
/// "ticks" of `scale` steps: the timer drops by one with chance 1/scale each step.
struct Props {
  Kind kind = Kind::kStatic;
  uint8_t terminal = 0;     // quarter cells per step
  uint8_t dispersion = 0;   // cells per step
  uint8_t round_share = 0;  // out of 256: grains that slip down knight's moves
  uint8_t settle_time = 0;  // steps
  uint8_t calm_limit = 0;   // where a liquid's calm counter saturates
  uint8_t cure_time = 0;    // steps, 0 = never
  uint8_t cures_into = 0;
  bool fluid = false;     // empty, liquid, gas or fire: something heavier may take its place
  bool airy = false;      // empty, gas or fire: what a burning particle needs beside it
  bool reactive = false;  // has reactions of its own (as `a`)
  bool flammable = false;
  bool rigid = false;         // falls as a rigid body once loose (static only)
  bool anchored = false;      // holds up rigid pieces
  uint8_t crumbles_into = 0;  // what a piece too small to be a body becomes; 0 = it is a body
  Behavior behavior = Behavior::kNone;
  Chance rate = kNever;  // a source's chance per step per free neighbour
  uint8_t burns_into = 0;
  uint8_t decays_into = 0;
  uint8_t life_min = 0, life_max = 0;  // ticks, 0 = forever
  Chance burn_out = kAlways;           // chance per step of burning with air that it burns out
  Chance life_tick = kAlways;          // chance per step the life timer drops
  Chance viscosity = kNever;           // chance per step a liquid holds still sideways
  Chance slide = kAlways;              // chance per step to take a free diagonal
  Chance flammability = kNever;
  Chance flames = kNever;
  Chance decay_yield = kAlways;
  Chance burn_yield = kAlways;  // share of burnt-out particles left as burns_into
  float density = 0.0f;
  float shatter_speed = 0.0f;  // cells/step of impact that breaks a body of it; 0 = never
  // Heat.
  bool holds = false;                                  // holds_temperature
  float ambient = 0.0f;                                // ambient_rate
  uint8_t hot_into = 0, hot_emits = 0, cold_into = 0;  // 0 with hot_at/cold_at = never: empty
  uint8_t blast = 0;                                   // explode: radius
  float temperature = 22.0f;
  float capacity = 1.0f;
  float hot_at = kNoTemperature, hot_latent = 0.0f;  // hot_at includes the latent heat
  float cold_at = -kNoTemperature, cold_latent = 0.0f;
  float ignites_at = kNoTemperature;
  float burn_temperature = 0.0f;  // the hottest its own burning makes it
  float burn_heat = 0.0f;         // heat it gives off each step it burns with air beside it
  Chance quenches = kNever;       // chance per step it puts out a burning neighbour
  // Air.
  AirRole air = AirRole::kPasses;
  float drift = 0.0f;                // wind_drift
  float surface_wind = 0.0f;         // surface_wind: a liquid's top cells go with the wind
  float flight_drag = 0.0f;          // flight_drag: a grain in flight is slowed towards the wind
  float breaks_above = kNoPressure;  // air units
  uint8_t breaks_into = 0;
  float fan_speed = 0.0f;       // cells per step
  float hot_pressure = 0.0f;    // air units per step per degree C above the air's
  float blast_pressure = 0.0f;  // air units
  // Electricity.
  Chance conducts = kNever;
  float spark_heat = 0.0f;
  uint8_t no_spark_from = kEdge;  // kEdge = none: nothing beyond the world sparks
  uint8_t toggled_by = kEdge;
  uint8_t toggles_into = 0;
  // What flips a switch (some material's toggled_by) takes no pulse from a switch: the current a
  // switch carries never reaches its own controls, so it never flips itself (The Powder Toy's
  // SWCH gives PSCN and NSCN none either).
  bool flips_switches = false;
  bool makes_charge = false;  // a battery or a spark: where one is, the step looks for charge
};

/// Whether a cell of `from` becoming `to` may let a rigid piece loose: it was rigid or held
/// pieces up, and is no longer so.
inline bool EndsSupport(const Props& from, const Props& to) {
  return (from.rigid && !to.rigid) || (from.anchored && !to.anchored);
}

/// One reaction as the step applies it: partner, products and chance.
struct Reaction {
  uint8_t b = 0;
  int16_t a_into = -1;  // -1 = unchanged
  int16_t b_into = -1;
  Chance chance = kNever;
  Chance b_chance = kAlways;  // share of the reactions that change b
  float min_t = -kNoTemperature, max_t = kNoTemperature;
};

/// The chances per step that a moving `a` (a powder, liquid, gas or flame) takes the place of a
/// fluid `b` under it (`sink`) or over it (`rise`), as Tables::sink and Tables::rise hold them
/// before reactions forbid some: by density, a liquid's swap slowed by `b_viscosity`; what
/// quenches a flame (`a_quenches`) neither sinks nor rises through one.
struct Displacement {
  float sink = 0.0f, rise = 0.0f;
};
Displacement DisplaceChances(const Props& a, const Props& b, float b_viscosity, bool a_quenches);

struct Tables {
  int count = 0;                                 // materials, without the edge
  std::array<Props, 256> props;                  // by id; 255 is the edge of the world
  std::vector<Chance> sink;                      // [a * 256 + b]: a moving down takes b's place
  std::vector<Chance> rise;                      // [a * 256 + b]: a moving up takes b's place
  std::vector<std::vector<Reaction>> reactions;  // by id of `a`
  std::vector<std::vector<Reaction>> at_rest;    // by id of `a`: when it cannot move
  uint8_t fire = 0;                              // the first material of kind fire: flames
  // Heat exchange of a pair (a above or left of b), by a * 256 + b: the share of their
  // difference each one moves, so that capacity x change is equal and opposite.
  std::vector<float> heat_a, heat_b;
  // By id: a cell whose temperature is at or below heat_lo, or at or above heat_hi, has
  // something to do about it (change phase, catch fire, go back to the temperature it holds).
  std::array<float, 256> heat_lo, heat_hi;
  // By id: where a particle is taking in (or giving up) the latent heat of a change of phase:
  // water between 100 and 125 C on its way to steam, ice between 0 and 20 C, steam between 95
  // and 40 C. There it passes heat on as if it were at the temperature of the change.
  struct Latent {
    float hot_from = kNoTemperature * 2, hot_to = kNoTemperature * 2;
    float cold_from = -kNoTemperature * 2, cold_to = -kNoTemperature * 2;
  };
  std::array<Latent, 256> latent{};
  // The blast's cells, furthest first, by radius: offsets (dx, dy).
  std::vector<std::vector<std::pair<int8_t, int8_t>>> blasts;
  // By id: kPowder or kLiquid for a powder or liquid whose update, while it is not burning, is
  // its kind's motion alone (no behaviour, no reactions, and it falls into empty cells without
  // a roll); else kEmpty. The step updates these without the rules' dispatch.
  std::array<Kind, 256> mover{};
  // By id: 1 for what a liquid spreading sideways stops at (anything but empty, gases and
  // flames).
  std::array<uint8_t, 256> stops_spread{};
  // By id, what the air reads of a cell (air_system.cpp): kAirLiquid | kAirBlocks | kAirFan.
  std::array<uint8_t, 256> air_read{};
  static constexpr uint8_t kAirLiquid = 1, kAirBlocks = 2, kAirFan = 4;
  // By id, what a cell is to the rigid bodies' outline of the world (bodies.cpp,
  // BodySystem::ReadSolid): kBodyNever (nothing a body collides with), kBodyStatic (solid unless a
  // body owns it) or kBodyPowder (solid only at rest on a static or powder cell). Read for every
  // marked cell near a body at every step, so a byte a material rather than its Props' cache lines.
  std::array<uint8_t, 256> body_read{};
  static constexpr uint8_t kBodyNever = 0, kBodyStatic = 1, kBodyPowder = 2;
  // By id, what writing a moved body back asks of its cells (bodies_write.cpp), or'd over
  // them: kBodyFan (it drives the air) | kBodyCharges (it makes charge).
  std::array<uint8_t, 256> body_write{};
  static constexpr uint8_t kBodyFan = 1, kBodyCharges = 2;
  float least_break = kNoPressure;  // the lowest breaks_above of any material
  float least_shatter = 0.0f;       // the lowest shatter_speed of any static material, 0: none
  int reach = 1;  // furthest cell whose contents change what a rule does to the cell it updates
  /// Whether a cell of material `m` at `celsius` has nothing to do about its temperature
  /// (temperatures are never NaN).
  bool HeatCalm(uint8_t m, float celsius) const {
    return celsius > heat_lo[m] && celsius < heat_hi[m];
  }
  /// The temperature a cell of material `m` holding `celsius` is at, as it conducts and as a
  /// thermometer reads it: inside the latent band of a change of phase, the change's own (ice
  /// taking in the heat to melt is at 0 C); elsewhere, past the band's end too (a change that
  /// waits for room for what it gives off), `celsius`.
  float Sensed(uint8_t m, float celsius) const {
    const Latent& l = latent[m];
    if (celsius > l.hot_from && celsius < l.hot_to) return l.hot_from;
    if (celsius < l.cold_from && celsius > l.cold_to) return l.cold_from;
    return celsius;
  }
  Chance Sink(uint8_t a, uint8_t b) const { return sink[a * 256u + b]; }
  /// Whether a liquid of material `a` spreads sideways into a cell of `b`: one that is empty, a
  /// gas or a flame, or a lighter liquid it sinks through, which it spreads under as along a
  /// floor (wet cement poured into water spreads over the bottom as on a dry floor).
  bool SpreadsInto(uint8_t a, uint8_t b) const {
    return !stops_spread[b] || sink[a * 256u + b] != kNever;
  }
  Chance Rise(uint8_t a, uint8_t b) const { return rise[a * 256u + b]; }
};

}  // namespace sandfall::detail
