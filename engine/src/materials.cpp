// MaterialTable: checks a list of material and reaction definitions and compiles them into the
// dense tables the step reads.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <unordered_map>

#include "sandfall/engine.h"
#include "sandfall/material_keys.h"
#include "tables.h"

namespace sandfall {
namespace {

using detail::Behavior;
using detail::Chance;
using detail::Props;
using detail::ToChance;
using Where = MaterialError::Where;

constexpr float kAirDensity = 1.2f;

[[noreturn]] void Fail(Where where, int index, const std::string& key, const std::string& what) {
  throw MaterialError(where, index, key, what);
}

bool ValidName(const std::string& name) {
  if (name.empty() || name.size() > 32 || !(name[0] >= 'a' && name[0] <= 'z')) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

/// A bound as a message shows it: 0, 1, 15.75.
std::string Decimal(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string Hex(uint32_t rgb) {
  static const char* digits = "0123456789abcdef";
  std::string s = "#";
  for (int shift = 20; shift >= 0; shift -= 4) s += digits[(rgb >> shift) & 0xF];
  return s;
}

/// Ticks of `scale` steps so that `steps` fits the 8-bit timer.
int TickScale(int max_steps) {
  return std::max(1, (max_steps + 254) / 255);
}

/// Chance that a heavier fluid or grain swaps with a lighter fluid in one step.
float SwapChance(float heavy, float light, float viscosity) {
  float base = std::min(1.0f, 1.5f * (heavy - light) / heavy);
  return std::max(0.02f, base * (1.0f - 0.9f * viscosity));
}

/// Chance per step that a gas lighter than air rises into an empty cell (or a heavier gas
/// sinks into one).
float Buoyancy(float a, float b) {
  float diff = std::abs(b - a) / std::max(a, b);
  return std::clamp(2.0f * diff, 0.05f, 1.0f);
}

bool Movable(Kind k) {
  return k == Kind::kPowder || k == Kind::kLiquid || k == Kind::kGas;
}

}  // namespace

MaterialTable::~MaterialTable() = default;

int MaterialTable::Find(std::string_view name) const {
  for (size_t i = 0; i < defs_.size(); ++i)
    if (defs_[i].name == name) return static_cast<int>(i);
  return -1;
}

int MaterialTable::FindColor(uint32_t rgb) const {
  for (size_t i = 0; i < defs_.size(); ++i)
    if (defs_[i].color == rgb) return static_cast<int>(i);
  return -1;
}

MaterialTable::MaterialTable(std::vector<MaterialDef> materials, std::vector<ReactionDef> reactions)
    : defs_(std::move(materials)), reactions_(std::move(reactions)) {
  const int n = static_cast<int>(defs_.size());
  if (n == 0 || defs_[0].name != "empty" || defs_[0].kind != Kind::kEmpty)
    Fail(Where::kTable, 0, "name", "the first material must be \"empty\" of kind empty");
  if (n > kMaxMaterials)
    Fail(Where::kTable, kMaxMaterials, "name",
         "too many materials: " + std::to_string(n) + " (at most 255)");

  std::unordered_map<std::string, int> by_name;
  std::unordered_map<uint32_t, int> by_color;
  std::vector<Behavior> behaviors(static_cast<size_t>(n), Behavior::kNone);
  for (int i = 0; i < n; ++i) {
    const MaterialDef& m = defs_[static_cast<size_t>(i)];
    auto fail = [&](const char* key, const std::string& what) {
      Fail(Where::kMaterial, i, key, "material \"" + m.name + "\": " + what);
    };
    if (!ValidName(m.name))
      Fail(Where::kMaterial, i, "name",
           "bad material name \"" + m.name + "\" (lower-case letters, digits and _)");
    if (!by_name.emplace(m.name, i).second) fail("name", "duplicate name");
    if (m.color > 0xFFFFFF) fail("color", "colour out of range");
    if (i > 0 && m.color == 0) fail("color", "black is reserved for empty");
    if (i == 0 && m.color != 0) fail("color", "empty must be black (#000000)");
    if (auto [it, fresh] = by_color.emplace(m.color, i); !fresh)
      fail("color", "colour " + Hex(m.color) + " is already used by \"" +
                        defs_[static_cast<size_t>(it->second)].name + "\"");
    if (i > 0 && m.kind == Kind::kEmpty) fail("kind", "only the first material may be empty");
    if (!(m.density > 0.0f) || !std::isfinite(m.density) || m.density > 1e6f)
      fail("density", "density must be above 0 and at most 1000000 kg/m^3");
    // The bounds of the key list (sandfall/material_keys.h). A key left at its default needs
    // none: breaks_above's is "never", far past its bounds.
    static const MaterialDef kDefaults;
    for (const MaterialKey& k : MaterialKeys()) {
      if (!k.bounded) continue;
      if (k.number && m.*k.number == kDefaults.*k.number) continue;
      const double v = k.number ? static_cast<double>(m.*k.number) : m.*k.whole;
      if (!(v >= k.lo && v <= k.hi))
        fail(k.name.data(), std::string(k.name) + " must be between " + Decimal(k.lo) + " and " +
                                Decimal(k.hi) + std::string(k.unit));
    }
    if (m.burn_time_min < 0 || m.burn_time_max < m.burn_time_min || m.burn_time_max > 60000)
      fail("burn_time", "burn_time must be 0 <= min <= max <= 60000 steps");
    if (m.life_min < 0 || m.life_max < m.life_min || m.life_max > 60000)
      fail("life", "life must be 0 <= min <= max <= 60000 steps");
    if (m.life_max > 0 && m.kind != Kind::kGas && m.kind != Kind::kFire)
      fail("life", "only gases and fire have a life");
    if (m.cure_time > 0 && m.kind != Kind::kLiquid) fail("cure_time", "only liquids cure");
    if (m.cure_time > 0 && m.cures_into.empty()) fail("cures_into", "cure_time needs cures_into");
    if (m.flammability > 0.0f && (m.kind == Kind::kEmpty || m.kind == Kind::kFire))
      fail("flammability", "empty and fire cannot burn");
    // The behaviour's name, parsed once here; its own checks are in its rule file.
    const std::optional<Behavior> parsed = detail::ParseBehavior(m.behavior);
    if (!parsed)
      fail("behavior", "unknown behavior \"" + m.behavior + "\" (" + detail::BehaviorNames() + ")");
    behaviors[static_cast<size_t>(i)] = *parsed;
    if (*parsed != Behavior::kNone)
      if (const detail::BehaviorProblem bad = detail::RuleOf(*parsed).check(m); !bad.what.empty())
        fail(bad.key, bad.what);
    if (m.breaks_above < kNoPressure && m.kind != Kind::kStatic)
      fail("breaks_above", "only static materials break under pressure");

    auto degrees = [&](const char* key, float v) {
      if (!(v >= kMinTemperature && v <= kMaxTemperature))
        fail(key, std::string(key) + " must be between -273 and 9999 degrees C");
    };
    degrees("temperature", m.temperature);
    if (!(m.heat_capacity > 0.0f && m.heat_capacity <= 100.0f))
      fail("heat_capacity", "heat_capacity must be above 0 and at most 100");
    if (m.holds_temperature && m.kind != Kind::kStatic)
      fail("holds_temperature", "only static materials hold their temperature");
    const bool hot = m.hot_at < kNoTemperature;
    const bool cold = m.cold_at > -kNoTemperature;
    if (hot) degrees("hot_at", m.hot_at);
    if (cold) degrees("cold_at", m.cold_at);
    if (hot != !m.hot_into.empty()) fail("hot_into", "hot_at and hot_into go together");
    if (cold != !m.cold_into.empty()) fail("cold_into", "cold_at and cold_into go together");
    if (!m.hot_emits.empty() && !hot) fail("hot_emits", "hot_emits needs hot_at");
    if (!(m.hot_latent >= 0.0f && m.hot_latent <= 5000.0f))
      fail("hot_latent", "hot_latent must be between 0 and 5000 degrees");
    if (!(m.cold_latent >= 0.0f && m.cold_latent <= 5000.0f))
      fail("cold_latent", "cold_latent must be between 0 and 5000 degrees");
    if (hot && cold && !(m.cold_at < m.hot_at)) fail("cold_at", "cold_at must be below hot_at");
    if (hot && !(m.temperature < m.hot_at + m.hot_latent))
      fail("temperature", "a new particle would change at once: temperature reaches hot_at");
    if (cold && !(m.temperature > m.cold_at - m.cold_latent))
      fail("temperature", "a new particle would change at once: temperature reaches cold_at");
    if (m.ignites_at < kNoTemperature) {
      degrees("ignites_at", m.ignites_at);
      if (m.flammability <= 0.0f && *parsed != Behavior::kExplode)
        fail("ignites_at", "only what burns has an ignition point (flammability above 0)");
      if (!(m.temperature < m.ignites_at))
        fail("temperature",
             "a new particle would catch fire at once: temperature reaches ignites_at");
    }
    if (m.burn_temperature != 0.0f) degrees("burn_temperature", m.burn_temperature);
    if (m.conducts > 0.0f &&
        (m.kind == Kind::kEmpty || m.kind == Kind::kGas || m.kind == Kind::kFire))
      fail("conducts", "only static materials, powders and liquids conduct");
    if (m.toggled_by.empty() != m.toggles_into.empty())
      fail("toggles_into", "toggled_by and toggles_into go together");
  }

  auto product = [&](Where where, int index, const char* key, const std::string& name) -> int {
    if (name.empty()) return -1;
    auto it = by_name.find(name);
    if (it == by_name.end())
      Fail(where, index, key, std::string(key) + ": unknown material \"" + name + "\"");
    return it->second;
  };

  tables_ = std::make_unique<detail::Tables>();
  detail::Tables& t = *tables_;
  t.count = n;
  int fire = -1;
  for (int i = 0; i < n && fire < 0; ++i)
    if (defs_[static_cast<size_t>(i)].kind == Kind::kFire) fire = i;

  int reach = 1;
  for (int i = 0; i < n; ++i) {
    const MaterialDef& m = defs_[static_cast<size_t>(i)];
    Props& p = t.props[static_cast<size_t>(i)];
    p.kind = m.kind;
    p.density = m.density;
    p.fluid = m.kind == Kind::kEmpty || m.kind == Kind::kLiquid || m.kind == Kind::kGas ||
              m.kind == Kind::kFire;
    p.airy = m.kind == Kind::kEmpty || m.kind == Kind::kGas || m.kind == Kind::kFire;
    p.terminal = static_cast<uint8_t>(std::lround(m.terminal_speed * 4.0f));
    p.dispersion = static_cast<uint8_t>(m.dispersion);
    p.round_share =
        static_cast<uint8_t>(std::clamp<long>(std::lround((1.0f - m.friction) * 256.0f), 0, 255));
    p.viscosity = ToChance(m.viscosity);
    p.slide =
        m.kind == Kind::kPowder ? ToChance(detail::kPowderSlide) : ToChance(1.0f - m.viscosity);
    p.settle_time = static_cast<uint8_t>(m.settle_time);
    p.cure_time = static_cast<uint8_t>(m.cure_time);
    p.calm_limit = static_cast<uint8_t>(std::max(m.settle_time, m.cure_time));
    int cures = product(Where::kMaterial, i, "cures_into", m.cures_into);
    p.cures_into = static_cast<uint8_t>(std::max(cures, 0));
    p.flammable = m.flammability > 0.0f;
    p.behavior = behaviors[static_cast<size_t>(i)];
    p.rate = ToChance(m.rate);
    p.flammability = ToChance(m.flammability);
    p.flames = ToChance(m.flames);
    if (p.flammable && fire < 0)
      Fail(Where::kMaterial, i, "flammability",
           "material \"" + m.name + "\" burns, but no material is of kind fire");
    // A burn has no memory: each step it burns with air it may end, so that a particle put
    // out and lit again has no fresh store of heat to give, and on average it burns (and gives
    // off burn_heat) for the middle of its burn time.
    const float burn_steps =
        std::max(1.0f, 0.5f * static_cast<float>(m.burn_time_min + m.burn_time_max));
    p.burn_out = ToChance(1.0f / burn_steps);
    p.burns_into =
        static_cast<uint8_t>(std::max(product(Where::kMaterial, i, "burns_into", m.burns_into), 0));
    int life_scale = TickScale(m.life_max);
    p.life_min = static_cast<uint8_t>(m.life_max > 0 ? std::max(1, m.life_min / life_scale) : 0);
    p.life_max = static_cast<uint8_t>(
        m.life_max > 0 ? std::max<int>(p.life_min, m.life_max / life_scale) : 0);
    p.life_tick = ToChance(1.0f / static_cast<float>(life_scale));
    p.decays_into = static_cast<uint8_t>(
        std::max(product(Where::kMaterial, i, "decays_into", m.decays_into), 0));
    p.decay_yield = ToChance(m.decay_yield);
    p.burn_yield = ToChance(m.burn_yield);
    int fall_cells = (p.terminal + 3) / 4;
    reach = std::max({reach, fall_cells, static_cast<int>(p.dispersion)});

    p.temperature = m.temperature;
    p.capacity = m.heat_capacity;
    p.holds = m.holds_temperature;
    p.rigid = m.rigid && m.kind == Kind::kStatic;
    // A static material that is not rigid never moves: it holds up what rests on it, as a wall
    // does, whether the file says so or not.
    p.anchored = m.anchored || (m.kind == Kind::kStatic && !p.rigid);
    if (!m.crumbles_into.empty())
      p.crumbles_into = static_cast<uint8_t>(
          std::max(product(Where::kMaterial, i, "crumbles_into", m.crumbles_into), 0));
    p.shatter_speed = p.rigid ? m.shatter_speed : 0.0f;
    p.ambient = m.ambient_rate;
    if (m.hot_at < kNoTemperature) {
      p.hot_at = m.hot_at + m.hot_latent;
      p.hot_latent = m.hot_latent;
      p.hot_into = static_cast<uint8_t>(product(Where::kMaterial, i, "hot_into", m.hot_into));
      p.hot_emits =
          static_cast<uint8_t>(std::max(product(Where::kMaterial, i, "hot_emits", m.hot_emits), 0));
    }
    if (m.cold_at > -kNoTemperature) {
      p.cold_at = m.cold_at - m.cold_latent;
      p.cold_latent = m.cold_latent;
      p.cold_into = static_cast<uint8_t>(product(Where::kMaterial, i, "cold_into", m.cold_into));
    }
    p.ignites_at = m.ignites_at;
    p.burn_temperature = m.burn_temperature;
    if (p.flammable) {
      // What it holds, given off evenly over the mean length of a burn.
      const float heat = m.burn_heat > 0.0f ? m.burn_heat : m.heat_capacity * m.burn_temperature;
      p.burn_heat = heat / burn_steps;
    }
    p.quenches = ToChance(m.quenches);
    p.conducts = ToChance(m.conducts);
    p.spark_heat = m.spark_heat;
    if (const int from = product(Where::kMaterial, i, "no_spark_from", m.no_spark_from); from >= 0)
      p.no_spark_from = static_cast<uint8_t>(from);
    if (const int by = product(Where::kMaterial, i, "toggled_by", m.toggled_by); by >= 0) {
      p.toggled_by = static_cast<uint8_t>(by);
      p.toggles_into =
          static_cast<uint8_t>(product(Where::kMaterial, i, "toggles_into", m.toggles_into));
    }
    p.makes_charge = p.behavior == Behavior::kBattery || p.behavior == Behavior::kSpark;
    if (p.toggled_by != kEdge) t.props[p.toggled_by].flips_switches = true;
    if (p.behavior == Behavior::kExplode) {
      // A blast reads and writes far, but whether it happens depends on the exploding
      // particle alone (it burns), and it marks what it writes itself: it adds nothing to
      // the reach.
      p.blast = static_cast<uint8_t>(m.blast_radius);
    }
    p.air = p.behavior == Behavior::kFan ? detail::AirRole::kFan
            : m.kind == Kind::kStatic    ? detail::AirRole::kBlocks
                                         : detail::AirRole::kPasses;
    p.drift = m.wind_drift;
    p.surface_wind = m.surface_wind;
    p.flight_drag = m.flight_drag;
    if (m.breaks_above < kNoPressure) {
      p.breaks_above = m.breaks_above;
      p.breaks_into = static_cast<uint8_t>(
          std::max(product(Where::kMaterial, i, "breaks_into", m.breaks_into), 0));
      t.least_break = std::min(t.least_break, m.breaks_above);
    }
    p.fan_speed = m.fan_speed;
    p.hot_pressure = m.hot_pressure / 100.0f;
    p.blast_pressure = m.blast_pressure;
  }
  // The edge of the world: never moves, never burns, never reacts, nothing enters it.
  Props& edge = t.props[kEdge];
  edge = Props{};
  edge.kind = Kind::kStatic;
  edge.density = 1e9f;

  t.fire = static_cast<uint8_t>(std::max(fire, 0));
  t.reach = reach + 1;

  // Heat exchange: the pair's conductance is the harmonic mean of their conductivities (heat
  // crosses both halves in series), at most a quarter of the difference per step so that a
  // cell with four neighbours never overshoots; each side moves by the other's share of the
  // capacity.
  t.heat_a.assign(256 * 256, 0.0f);
  t.heat_b.assign(256 * 256, 0.0f);
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      const MaterialDef& ma = defs_[static_cast<size_t>(a)];
      const MaterialDef& mb = defs_[static_cast<size_t>(b)];
      const float ka = ma.conductivity, kb = mb.conductivity;
      if (ka <= 0.0f || kb <= 0.0f) continue;
      const float f = 0.25f * 2.0f * ka * kb / (ka + kb);
      const float ca = ma.heat_capacity, cb = mb.heat_capacity;
      t.heat_a[static_cast<size_t>(a * 256 + b)] = f * cb / (ca + cb);
      t.heat_b[static_cast<size_t>(a * 256 + b)] = f * ca / (ca + cb);
    }
  }
  t.heat_lo.fill(-kNoTemperature * 2);
  t.heat_hi.fill(kNoTemperature * 2);
  for (int i = 0; i < n; ++i) {
    const Props& p = t.props[static_cast<size_t>(i)];
    float lo = p.cold_at, hi = p.hot_at;
    if (p.flammable || p.behavior == detail::Behavior::kExplode) hi = std::min(hi, p.ignites_at);
    if (p.holds || p.ambient > 0.0f) {
      lo = std::nextafter(p.temperature, -kNoTemperature);
      hi = std::nextafter(p.temperature, kNoTemperature);
    }
    t.heat_lo[static_cast<size_t>(i)] = lo;
    t.heat_hi[static_cast<size_t>(i)] = hi;
  }
  for (int i = 0; i < n; ++i) {
    const Props& p = t.props[static_cast<size_t>(i)];
    detail::Tables::Latent& l = t.latent[static_cast<size_t>(i)];
    if (p.hot_latent > 0.0f) l.hot_from = p.hot_at - p.hot_latent, l.hot_to = p.hot_at;
    if (p.cold_latent > 0.0f) l.cold_from = p.cold_at + p.cold_latent, l.cold_to = p.cold_at;
  }
  t.blasts.assign(11, {});
  for (int r = 1; r <= 10; ++r) {
    auto& cells = t.blasts[static_cast<size_t>(r)];
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx)
        if (dx * dx + dy * dy <= r * r + r && (dx || dy))
          cells.emplace_back(static_cast<int8_t>(dx), static_cast<int8_t>(dy));
    std::stable_sort(cells.begin(), cells.end(), [](auto p, auto q) {
      return p.first * p.first + p.second * p.second > q.first * q.first + q.second * q.second;
    });
  }

  auto m_viscosity = [&](int id) { return defs_[static_cast<size_t>(id)].viscosity; };
  auto m_quenches = [&](int id) { return defs_[static_cast<size_t>(id)].quenches > 0.0f; };
  t.sink.assign(256 * 256, detail::kNever);
  t.rise.assign(256 * 256, detail::kNever);
  for (int a = 0; a < n; ++a) {
    const Props& pa = t.props[static_cast<size_t>(a)];
    if (!Movable(pa.kind) && pa.kind != Kind::kFire) continue;
    for (int b = 0; b < n; ++b) {
      const Props& pb = t.props[static_cast<size_t>(b)];
      if (!pb.fluid || a == b) continue;
      float da = pa.density, db = pb.density;
      bool gaslike = pa.kind == Kind::kGas || pa.kind == Kind::kFire;
      float p_sink = 0.0f, p_rise = 0.0f;
      if (pb.kind == Kind::kEmpty) {
        if (!gaslike)
          p_sink = 1.0f;
        else if (da > kAirDensity && pa.kind == Kind::kGas)
          p_sink = Buoyancy(da, kAirDensity);
        else if (da < kAirDensity)
          p_rise = Buoyancy(da, kAirDensity);
      } else if (da > db && pa.kind != Kind::kFire) {
        p_sink = gaslike ? Buoyancy(da, db) : SwapChance(da, db, m_viscosity(b));
      } else if (da < db && pa.kind != Kind::kPowder && (pa.kind != Kind::kFire || pb.airy)) {
        // Flames only move through air and gases, never up through a liquid.
        p_rise = gaslike ? Buoyancy(da, db) : SwapChance(db, da, m_viscosity(b));
      }
      // What quenches a flame meets it where they touch and puts it out (fire.cpp), and then
      // falls on into the smoke it leaves: a flame it fell into would ride up through it.
      if (pb.kind == Kind::kFire && m_quenches(a)) p_sink = p_rise = 0.0f;
      t.sink[static_cast<size_t>(a * 256 + b)] = ToChance(p_sink);
      t.rise[static_cast<size_t>(a * 256 + b)] = ToChance(p_rise);
    }
  }

  t.reactions.assign(static_cast<size_t>(n), {});
  t.at_rest.assign(static_cast<size_t>(n), {});
  for (int r = 0; r < static_cast<int>(reactions_.size()); ++r) {
    const ReactionDef& d = reactions_[static_cast<size_t>(r)];
    int a = product(Where::kReaction, r, "a", d.a);
    int b = product(Where::kReaction, r, "b", d.b);
    if (a < 0) Fail(Where::kReaction, r, "a", "reaction needs a material a");
    if (b < 0) Fail(Where::kReaction, r, "b", "reaction needs a material b");
    if (!(d.chance >= 0.0f && d.chance <= 1.0f))
      Fail(Where::kReaction, r, "chance", "chance must be between 0 and 1");
    if (a == 0) Fail(Where::kReaction, r, "a", "empty cannot react");
    if (d.at_rest && t.props[static_cast<size_t>(a)].kind != Kind::kPowder)
      Fail(Where::kReaction, r, "at_rest", "an at_rest reaction needs a powder as a");
    for (const auto* lists : {&t.reactions, &t.at_rest})
      for (const detail::Reaction& other : (*lists)[static_cast<size_t>(a)])
        if (other.b == b)
          Fail(Where::kReaction, r, "b",
               "a reaction of \"" + d.a + "\" with \"" + d.b + "\" is already defined");
    auto& list = (d.at_rest ? t.at_rest : t.reactions)[static_cast<size_t>(a)];
    detail::Reaction rx;
    rx.b = static_cast<uint8_t>(b);
    rx.a_into = static_cast<int16_t>(product(Where::kReaction, r, "a_into", d.a_into));
    rx.b_into = static_cast<int16_t>(product(Where::kReaction, r, "b_into", d.b_into));
    rx.chance = ToChance(d.chance);
    if (!(d.b_into_chance >= 0.0f && d.b_into_chance <= 1.0f))
      Fail(Where::kReaction, r, "b_into_chance", "b_into_chance must be between 0 and 1");
    rx.b_chance = ToChance(d.b_into_chance);
    if (!(d.min_temperature <= d.max_temperature))
      Fail(Where::kReaction, r, "min_temperature",
           "min_temperature must not be above max_temperature");
    rx.min_t = d.min_temperature;
    rx.max_t = d.max_temperature;
    list.push_back(rx);
    if (d.at_rest) continue;  // the powder still sinks, and reacts where it settles
    t.props[static_cast<size_t>(a)].reactive = true;
    // Materials that react meet at their contact; they never pass through each other. But a
    // flame is a hot gas: what is heavier falls into it (water poured on a fire falls through
    // the flames and quenches them as it goes).
    if (t.props[static_cast<size_t>(a)].kind == Kind::kFire ||
        t.props[static_cast<size_t>(b)].kind == Kind::kFire)
      continue;
    for (size_t i : {static_cast<size_t>(a * 256 + b), static_cast<size_t>(b * 256 + a)})
      t.sink[i] = t.rise[i] = detail::kNever;
  }
  for (int i = 0; i < 256; ++i)
    t.stops_spread[static_cast<size_t>(i)] = !t.props[static_cast<size_t>(i)].airy;
  for (size_t i = 0; i < 256; ++i) {
    const Props& p = t.props[i];
    t.air_read[i] =
        static_cast<uint8_t>((p.kind == Kind::kLiquid ? detail::Tables::kAirLiquid : 0) |
                             (p.air == detail::AirRole::kBlocks ? detail::Tables::kAirBlocks : 0) |
                             (p.air == detail::AirRole::kFan ? detail::Tables::kAirFan : 0));
  }
  for (size_t i = 0; i < 256; ++i) {
    const Kind k = t.props[i].kind;
    t.body_read[i] = k == Kind::kStatic   ? detail::Tables::kBodyStatic
                     : k == Kind::kPowder ? detail::Tables::kBodyPowder
                                          : detail::Tables::kBodyNever;
    t.body_write[i] =
        static_cast<uint8_t>((t.props[i].fan_speed > 0 ? detail::Tables::kBodyFan : 0) |
                             (t.props[i].makes_charge ? detail::Tables::kBodyCharges : 0));
  }
  t.mover.fill(Kind::kEmpty);
  for (int i = 1; i < n; ++i) {
    const Props& p = t.props[static_cast<size_t>(i)];
    if (p.kind == Kind::kStatic && p.shatter_speed > 0 &&
        (t.least_shatter == 0 || p.shatter_speed < t.least_shatter))
      t.least_shatter = p.shatter_speed;
    if ((p.kind == Kind::kPowder || p.kind == Kind::kLiquid) && !p.reactive &&
        p.behavior == detail::Behavior::kNone &&
        t.Sink(static_cast<uint8_t>(i), 0) == detail::kAlways)
      t.mover[static_cast<size_t>(i)] = p.kind;
  }
}

}  // namespace sandfall
