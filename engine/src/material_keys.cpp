// The list of material keys (sandfall/material_keys.h): each key's member of MaterialDef, its
// bounds and its row of the table in docs/materials.md.
#include "sandfall/material_keys.h"

namespace sandfall {
namespace {

/// A key of the list, as each helper below begins it from what its type implies (its member,
/// the docs' word for its type), finished by its bounds and its docs.
struct Key {
  MaterialKey key;

  /// The engine refuses a value outside [lo, hi]: "<key> must be between <lo> and <hi><unit>".
  constexpr Key Within(double lo, double hi, std::string_view unit = {}) const {
    Key k = *this;
    k.key.bounded = true, k.key.lo = lo, k.key.hi = hi, k.key.unit = unit;
    return k;
  }
  /// The docs' default and meaning.
  constexpr Key Doc(std::string_view def, std::string_view meaning) const {
    Key k = *this;
    k.key.doc_default = def, k.key.doc_meaning = meaning;
    return k;
  }
  /// Every material says it: the docs' default is "required".
  constexpr Key Required(std::string_view meaning) const {
    Key k = Doc("required", meaning);
    k.key.required = true;
    return k;
  }
  /// Shown in the docs' row of the key before it, which gives its default and meaning.
  constexpr Key WithPrevious() const {
    Key k = *this;
    k.key.doc_with_previous = true;
    return k;
  }
  constexpr operator MaterialKey() const { return key; }
};

constexpr Key Begin(std::string_view name, KeyType type, std::string_view doc_type) {
  Key k;
  k.key.name = name, k.key.type = type, k.key.doc_type = doc_type;
  return k;
}

constexpr Key Text(std::string_view name, std::string MaterialDef::*m) {
  Key k = Begin(name, KeyType::kText, "string");
  k.key.text = m;
  return k;
}

constexpr Key Material(std::string_view name, std::string MaterialDef::*m) {
  Key k = Begin(name, KeyType::kMaterial, "material");
  k.key.text = m;
  return k;
}

constexpr Key Behavior(std::string_view name, std::string MaterialDef::*m) {
  Key k = Begin(name, KeyType::kBehavior, "string");
  k.key.text = m;
  return k;
}

constexpr Key Color(std::string_view name, uint32_t MaterialDef::*m) {
  Key k = Begin(name, KeyType::kColor, "`\"#rrggbb\"`");
  k.key.color = m;
  return k;
}

constexpr Key KindOf(std::string_view name, Kind MaterialDef::*m) {
  Key k = Begin(name, KeyType::kKind, "string");
  k.key.kind = m;
  return k;
}

constexpr Key Number(std::string_view name, float MaterialDef::*m, std::string_view doc_type) {
  Key k = Begin(name, KeyType::kNumber, doc_type);
  k.key.number = m;
  return k;
}

/// A number from 0 to 1: a chance, or a share of something.
constexpr Key Share(std::string_view name, float MaterialDef::*m) {
  return Number(name, m, "0..1").Within(0, 1);
}

constexpr Key Degrees(std::string_view name, float MaterialDef::*m,
                      std::string_view doc_type = "degrees") {
  Key k = Begin(name, KeyType::kDegrees, doc_type);
  k.key.number = m;
  return k;
}

constexpr Key Whole(std::string_view name, int MaterialDef::*m, std::string_view doc_type) {
  Key k = Begin(name, KeyType::kWhole, doc_type);
  k.key.whole = m;
  return k;
}

constexpr Key Range(std::string_view name, int MaterialDef::*min, int MaterialDef::*max) {
  Key k = Begin(name, KeyType::kRange, "steps or `[min, max]`");
  k.key.whole = min, k.key.whole_max = max;
  return k;
}

constexpr Key Flag(std::string_view name, bool MaterialDef::*m) {
  Key k = Begin(name, KeyType::kFlag, "bool");
  k.key.flag = m;
  return k;
}

// A key a line (and its docs' meaning; the docs' text lives here, and a test checks that
// docs/materials.md shows it).
const MaterialKey kKeys[] = {
    Text("name", &MaterialDef::name).Required("lower-case letters, digits and `_`; unique"),
    Text("description", &MaterialDef::description).Doc("`\"\"`", "one line, shown in the palette"),
    Color("color", &MaterialDef::color)
        .Required("the exact colour that stands for the material in scene PNGs, and its base "
                  "colour when drawn; unique, black only for `empty`"),
    KindOf("kind", &MaterialDef::kind)
        .Required("`empty`, `static`, `powder`, `liquid`, `gas` or `fire` (below)"),
    Number("density", &MaterialDef::density, "number")
        .Doc("1000",
             "kg/m^3. A heavier powder or liquid sinks through a lighter liquid or gas, with a "
             "chance per step that grows with the difference and falls with the lighter one's "
             "viscosity; gases lighter than air (1.2) rise"),
    Share("shade", &MaterialDef::shade)
        .Doc("0.1", "how much particles differ in brightness when drawn"),
    Share("glow", &MaterialDef::glow).Doc("0", "light the material gives off when drawn (fire)"),
    Number("terminal_speed", &MaterialDef::terminal_speed, "0..15.75")
        .Within(0, kMaxReach - 0.25, " cells per step")
        .Doc("0",
             "cells per step a falling powder or liquid reaches; it gains 0.25 cells per step "
             "every step it falls freely. 0 falls one cell per step"),
    Whole("dispersion", &MaterialDef::dispersion, "0..16")
        .Within(0, kMaxReach, " cells per step")
        .Doc("0", "cells per step a liquid spreads sideways, or a gas drifts"),
    Share("viscosity", &MaterialDef::viscosity)
        .Doc("0", "chance per step that a liquid holds still instead of spreading or sliding"),
    Share("friction", &MaterialDef::friction)
        .Doc("1",
             "share of a powder's grains that are rough and rest on slopes up to 45 degrees; the "
             "rest are round and slip down anything steeper than 26.6. Sand's 0.5 piles at about "
             "35 degrees"),
    Whole("settle_time", &MaterialDef::settle_time, "0..255")
        .Within(0, 255, " steps")
        .Doc("30",
             "steps a liquid keeps wandering sideways after it last fell; it is woken again when a "
             "neighbour moves away"),
    Share("flammability", &MaterialDef::flammability)
        .Doc("0",
             "chance per step, per burning neighbour, of catching fire, where it has air beside it "
             "(an empty cell, a gas or a flame)"),
    Range("burn_time", &MaterialDef::burn_time_min, &MaterialDef::burn_time_max)
        .Doc("0",
             "how long a burning particle burns with air beside it: on average the middle of the "
             "range, as each such step ends it with a chance of one in that many. A burn has no "
             "memory, so a particle put out and lit again has no fresh store of heat"),
    Share("flames", &MaterialDef::flames)
        .Doc("0.5",
             "chance per step that a burning particle puts a flame in an empty cell beside it (up "
             "first)"),
    Material("burns_into", &MaterialDef::burns_into)
        .Doc("`\"\"` (empty)", "what a burnt-out particle becomes"),
    Share("burn_yield", &MaterialDef::burn_yield)
        .Doc("1",
             "share of burnt-out particles left as `burns_into`; the rest go up in a last flame "
             "(the fire material), which opens the fuel behind them to the air. Wood leaves a "
             "little ash: most of its mass leaves as gas"),
    Range("life", &MaterialDef::life_min, &MaterialDef::life_max)
        .Doc("0 (forever)", "how long a gas or fire particle lives"),
    Material("decays_into", &MaterialDef::decays_into)
        .Doc("`\"\"` (empty)", "what a gas or fire particle becomes at the end of its life"),
    Share("decay_yield", &MaterialDef::decay_yield)
        .Doc("1", "share of expiring particles that become `decays_into`; the rest vanish"),
    Whole("cure_time", &MaterialDef::cure_time, "0..255")
        .Within(0, 255, " steps")
        .Doc("0 (never)",
             "steps a liquid must rest before it may set (then with a chance of 0.02 per step, so "
             "a puddle sets in patches over a second or two)"),
    Material("cures_into", &MaterialDef::cures_into)
        .Doc("`\"\"`", "what it sets into; required with `cure_time`"),
    Behavior("behavior", &MaterialDef::behavior)
        .Doc("`\"\"`",
             "a named behaviour in code: `source`, `drain`, `fan` (all static), `explode` (below), "
             "`battery` or `spark` (both static; docs/electricity.md)"),
    Share("rate", &MaterialDef::rate)
        .Doc("0.5", "a source's chance per step, per free neighbour, of pouring a particle"),
    Whole("blast_radius", &MaterialDef::blast_radius, "1..10")
        .Doc("0", "cells an `explode` blast reaches"),
    Number("fan_speed", &MaterialDef::fan_speed, "0..16")
        .Within(0, 16)
        .Doc("0", "a `fan`'s wind, cells per step, the way it was painted to blow ([air](air.md))"),
    Number("blast_pressure", &MaterialDef::blast_pressure, "0..256")
        .Within(0, 256)
        .Doc("0",
             "air units of pressure each exploding particle gives the air over it: the blast's "
             "pressure wave, which throws what is loose and breaks what is brittle"),
    Share("wind_drift", &MaterialDef::wind_drift)
        .Doc("0",
             "share of the wind a loose particle takes: a gas or flame is carried at the wind's "
             "speed times this, a grain on the surface is lifted into flight when that reaches 0.3 "
             "cells per step"),
    Share("surface_wind", &MaterialDef::surface_wind)
        .Doc("0",
             "a liquid: share of the wind over it its surface takes; a top cell moves one cell "
             "downwind with that chance a step once it reaches 0.05, so a wind piles a pool up on "
             "its far side"),
    Share("flight_drag", &MaterialDef::flight_drag)
        .Doc("0",
             "a powder in flight (lifted by the wind, or thrown): share of the gap between its "
             "velocity and the gusty wind around it it closes a step, so it drifts and flutters "
             "and falls slowly (ash 0.2); 0 flies on its own velocity"),
    Number("hot_pressure", &MaterialDef::hot_pressure, "0..10")
        .Within(0, 10)
        .Doc("0",
             "a gas or flame hotter than the air gives the air over it this many air units of "
             "pressure per step per 100 C above the air's temperature"),
    Number("breaks_above", &MaterialDef::breaks_above, "1..256 air units")
        .Within(1, 256, " air units")
        .Doc("never",
             "a static particle with air this pressed beside it (either way: a blast's wave or the "
             "suction behind it) becomes `breaks_into`"),
    Material("breaks_into", &MaterialDef::breaks_into).WithPrevious(),
    Degrees("temperature", &MaterialDef::temperature, "-273..9999")
        .Doc("22",
             "degrees C of a new particle; `empty`'s is the air's, the temperature of a new world"),
    Share("conductivity", &MaterialDef::conductivity)
        .Doc("0.2", "how fast it evens out its temperature with its neighbours; 0 insulates"),
    Number("heat_capacity", &MaterialDef::heat_capacity, "0..100")
        .Doc("1", "heat per degree, relative (water 4, rock 0.8, air 0.1)"),
    Flag("holds_temperature", &MaterialDef::holds_temperature)
        .Doc("false",
             "a static material that stays at its `temperature` whatever touches it (heater, "
             "cooler)"),
    Flag("rigid", &MaterialDef::rigid)
        .Doc("false",
             "a static solid whose connected pieces, once nothing anchored holds them, fall, "
             "tumble and land as rigid bodies (docs/bodies.md)"),
    Flag("anchored", &MaterialDef::anchored)
        .Doc("false",
             "holds up the rigid pieces it touches, as the world's edge does (a wall); every "
             "static material that is not `rigid` does, as it never moves"),
    Material("crumbles_into", &MaterialDef::crumbles_into)
        .Doc("\"\" (a body)",
             "a loose rigid piece of fewer than 4 cells becomes this, its powder, rather than a "
             "body"),
    Number("shatter_speed", &MaterialDef::shatter_speed, "0..100")
        .Within(0, 100, " cells per step")
        .Doc("0 (never)",
             "a rigid body of it breaks when an impact changes the speed of one of its cells by "
             "more than this many cells per step in one step: into pieces along cracks from the "
             "point of impact, and its `crumbles_into` there. A fall from h rows lands at about "
             "sqrt(h / 2): 3 is a drop of 18 rows (docs/bodies.md)"),
    Share("ambient_rate", &MaterialDef::ambient_rate)
        .Doc("0",
             "share of its difference from `temperature` that a cell gives up to (or takes from) "
             "the world outside each step. The air's (0.01) stands for convection, which the grid "
             "does not model: hot air rises away and cool air comes in, so a fire does not heat a "
             "room for ever and its ash cools within seconds. A world whose air has an ambient "
             "rate is not closed: its total heat drifts back towards the air's temperature"),
    Degrees("hot_at", &MaterialDef::hot_at)
        .Doc("never",
             "at `hot_at + hot_latent` the particle becomes `hot_into`, `hot_latent` degrees "
             "cooler: the latent heat it took to change, so a pot takes time to boil"),
    Number("hot_latent", &MaterialDef::hot_latent, "degrees").WithPrevious(),
    Material("hot_into", &MaterialDef::hot_into).WithPrevious(),
    Material("hot_emits", &MaterialDef::hot_emits)
        .Doc("`\"\"`",
             "also put into a free neighbour when it changes (saltwater leaves salt and gives off "
             "steam)"),
    Degrees("cold_at", &MaterialDef::cold_at)
        .Doc("never",
             "at `cold_at - cold_latent` it becomes `cold_into`, `cold_latent` degrees warmer"),
    Number("cold_latent", &MaterialDef::cold_latent, "degrees").WithPrevious(),
    Material("cold_into", &MaterialDef::cold_into).WithPrevious(),
    Degrees("ignites_at", &MaterialDef::ignites_at)
        .Doc(
            "never",
            "a flammable particle this hot catches fire by itself, if air or a flame is beside it"),
    Degrees("burn_temperature", &MaterialDef::burn_temperature)
        .Doc("0",
             "the hottest a burning particle's own burning makes it (a blast's flash is this hot)"),
    Number("burn_heat", &MaterialDef::burn_heat, "0..1000000")
        .Within(0, 1e6)
        .Doc("`heat_capacity` x `burn_temperature`",
             "the heat one cell gives off while it burns, in the units of `heat_capacity` x "
             "degrees (to boil a cell of water from 22 C takes about 400), spread evenly over its "
             "burn time and given off only while it has air beside it. It warms the particle up to "
             "`burn_temperature`; each flame it throws is as hot as it is and takes its heat from "
             "it"),
    Share("quenches", &MaterialDef::quenches)
        .Doc("0",
             "chance per step that it puts out a flame, or a burning solid or powder, that it "
             "touches (water 0.6). It takes from what it puts out as much heat as would bring it "
             "to `hot_at + hot_latent`, and boils if that is enough: water on embers hisses into "
             "steam and leaves them cool. A burning liquid floats free of it (oil burns on a pond) "
             "and is smothered only when it is under it"),
    Share("conducts", &MaterialDef::conducts)
        .Doc("0 (insulates)",
             "chance that a pulse in a neighbour passes into it (copper and metal 1, salt water 1, "
             "fresh water 0.3); see docs/electricity.md"),
    Number("spark_heat", &MaterialDef::spark_heat, "0..1000")
        .Within(0, 1000, " degrees")
        .Doc("0", "degrees C each pulse it carries adds to it: a wire fed by a battery warms"),
    Share("powered_glow", &MaterialDef::powered_glow)
        .Doc("0", "light it gives off when drawn while it holds charge (a lamp)"),
    Material("no_spark_from", &MaterialDef::no_spark_from)
        .Doc("`\"\"`",
             "it takes no pulse from a neighbour of this material: `pscn` takes none from `nscn`, "
             "so a pulse crosses the pair one way only (a diode)"),
    Material("toggled_by", &MaterialDef::toggled_by)
        .Doc("`\"\"`",
             "a pulse from a neighbour of this material turns it into `toggles_into` (and goes no "
             "further): a switch turned on by `pscn` and off by `nscn`"),
    Material("toggles_into", &MaterialDef::toggles_into).WithPrevious(),
};

}  // namespace

std::span<const MaterialKey> MaterialKeys() {
  return kKeys;
}

std::string MaterialKeysMarkdown() {
  std::string out = "| key | type | default | meaning |\n|---|---|---|---|\n";
  std::string keys, types;
  const MaterialKey* first = nullptr;
  auto row = [&] {
    if (first)
      out += "| " + keys + " | " + types + " | " + std::string(first->doc_default) + " | " +
             std::string(first->doc_meaning) + " |\n";
  };
  for (const MaterialKey& k : kKeys) {
    if (k.doc_with_previous) {
      keys += ", `" + std::string(k.name) + "`";
      types += ", " + std::string(k.doc_type);
      continue;
    }
    row();
    first = &k;
    keys = "`" + std::string(k.name) + "`";
    types = std::string(k.doc_type);
  }
  row();
  return out;
}

}  // namespace sandfall
