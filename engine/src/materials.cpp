// MaterialTable: checks a list of material and reaction definitions and compiles them into the
// dense tables the step reads.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <span>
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

namespace detail {

Displacement DisplaceChances(const Props& a, const Props& b, float b_viscosity, bool a_quenches) {
  const float da = a.density, db = b.density;
  const bool gaslike = a.kind == Kind::kGas || a.kind == Kind::kFire;
  Displacement d;
  if (b.kind == Kind::kEmpty) {
    if (!gaslike)
      d.sink = 1.0f;
    else if (da > kAirDensity && a.kind == Kind::kGas)
      d.sink = Buoyancy(da, kAirDensity);
    else if (da < kAirDensity)
      d.rise = Buoyancy(da, kAirDensity);
  } else if (da > db && a.kind != Kind::kFire) {
    d.sink = gaslike ? Buoyancy(da, db) : SwapChance(da, db, b_viscosity);
  } else if (da < db && a.kind != Kind::kPowder && (a.kind != Kind::kFire || b.airy)) {
    // Flames only move through air and gases, never up through a liquid.
    d.rise = gaslike ? Buoyancy(da, db) : SwapChance(db, da, b_viscosity);
  }
  // What quenches a flame meets it where they touch and puts it out (fire.cpp), and then falls
  // on into the smoke it leaves: a flame it fell into would ride up through it.
  if (b.kind == Kind::kFire && a_quenches) d.sink = d.rise = 0.0f;
  return d;
}

}  // namespace detail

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

namespace {

/// Compiles a list of definitions into the step's tables, a stage at a time: each stage checks
/// what it reads and throws a MaterialError naming the material or reaction, the key and what
/// is wrong, so that the first problem in the file's order is the one reported.
class Compiler {
 public:
  Compiler(std::span<const MaterialDef> defs, std::span<const ReactionDef> reactions)
      : defs_(defs), reactions_(reactions), n_(static_cast<int>(defs.size())) {}

  std::unique_ptr<detail::Tables> Run() {
    Validate();
    Props();
    Heat();
    Motion();
    Reactions();
    Lookups();
    return std::move(tables_);
  }

 private:
  const MaterialDef& Def(int i) const { return defs_[static_cast<size_t>(i)]; }
  detail::Props& P(int i) { return tables_->props[static_cast<size_t>(i)]; }

  // [SECTION] Validate: each material's keys, alone and together
  void Validate();
  void CheckIdentity(int i, std::unordered_map<uint32_t, int>& by_color);
  void CheckKeyBounds(int i) const;
  void CheckLifetimes(int i) const;
  void CheckBehavior(int i);
  void CheckHeat(int i) const;
  void CheckCharge(int i) const;
  [[noreturn]] void FailMaterial(int i, const char* key, const std::string& what) const {
    Fail(Where::kMaterial, i, key, "material \"" + Def(i).name + "\": " + what);
  }
  /// The id of the material a key names, -1 for none ("").
  int Product(Where where, int index, const char* key, const std::string& name) const;
  int Product(int i, const char* key, const std::string& name) const {
    return Product(Where::kMaterial, i, key, name);
  }
  /// The product as a Props field holds it, 0 (empty) for none.
  uint8_t ProductOrEmpty(int i, const char* key, const std::string& name) const {
    return static_cast<uint8_t>(std::max(Product(i, key, name), 0));
  }

  // [SECTION] Props: each material's row of the step's table
  void Props();
  void MotionProps(int i);
  void BurningProps(int i);
  void SolidProps(int i);
  void HeatProps(int i);
  void ChargeProps(int i);
  void AirProps(int i);

  // [SECTION] Heat, motion, reactions and lookups: the tables over pairs and over all
  void Heat();
  void Blasts();
  void Motion();
  void Reactions();
  void AddReaction(int r);
  void Lookups();

  std::span<const MaterialDef> defs_;
  std::span<const ReactionDef> reactions_;
  int n_;
  std::unordered_map<std::string, int> by_name_;
  std::vector<Behavior> behaviors_;
  int fire_ = -1;  // the first material of kind fire
  int reach_ = 1;
  std::unique_ptr<detail::Tables> tables_ = std::make_unique<detail::Tables>();
};

// [SECTION] Validate

void Compiler::Validate() {
  if (n_ == 0 || Def(0).name != "empty" || Def(0).kind != Kind::kEmpty)
    Fail(Where::kTable, 0, "name", "the first material must be \"empty\" of kind empty");
  if (n_ > kMaxMaterials)
    Fail(Where::kTable, kMaxMaterials, "name",
         "too many materials: " + std::to_string(n_) + " (at most 255)");
  std::unordered_map<uint32_t, int> by_color;
  behaviors_.assign(static_cast<size_t>(n_), Behavior::kNone);
  for (int i = 0; i < n_; ++i) {
    CheckIdentity(i, by_color);
    CheckKeyBounds(i);
    CheckLifetimes(i);
    CheckBehavior(i);
    CheckHeat(i);
    CheckCharge(i);
  }
}

// Its name, colour, kind and density: what tells it apart and what every material has.
void Compiler::CheckIdentity(int i, std::unordered_map<uint32_t, int>& by_color) {
  const MaterialDef& m = Def(i);
  if (!ValidName(m.name))
    Fail(Where::kMaterial, i, "name",
         "bad material name \"" + m.name + "\" (lower-case letters, digits and _)");
  if (!by_name_.emplace(m.name, i).second) FailMaterial(i, "name", "duplicate name");
  if (m.color > 0xFFFFFF) FailMaterial(i, "color", "colour out of range");
  if (i > 0 && m.color == 0) FailMaterial(i, "color", "black is reserved for empty");
  if (i == 0 && m.color != 0) FailMaterial(i, "color", "empty must be black (#000000)");
  if (auto [it, fresh] = by_color.emplace(m.color, i); !fresh)
    FailMaterial(i, "color",
                 "colour " + Hex(m.color) + " is already used by \"" + Def(it->second).name + "\"");
  if (i > 0 && m.kind == Kind::kEmpty)
    FailMaterial(i, "kind", "only the first material may be empty");
  if (!(m.density > 0.0f) || !std::isfinite(m.density) || m.density > 1e6f)
    FailMaterial(i, "density", "density must be above 0 and at most 1000000 kg/m^3");
}

// The bounds of the key list (sandfall/material_keys.h). A key left at its default needs none:
// breaks_above's is "never", far past its bounds.
void Compiler::CheckKeyBounds(int i) const {
  static const MaterialDef kDefaults;
  const MaterialDef& m = Def(i);
  for (const MaterialKey& k : MaterialKeys()) {
    if (!k.bounded) continue;
    if (k.number && m.*k.number == kDefaults.*k.number) continue;
    const double v = k.number ? static_cast<double>(m.*k.number) : m.*k.whole;
    if (!(v >= k.lo && v <= k.hi))
      FailMaterial(i, k.name.data(),
                   std::string(k.name) + " must be between " + Decimal(k.lo) + " and " +
                       Decimal(k.hi) + std::string(k.unit));
  }
}

// How long it burns, lives and takes to cure, and whether its kind may.
void Compiler::CheckLifetimes(int i) const {
  const MaterialDef& m = Def(i);
  if (m.burn_time_min < 0 || m.burn_time_max < m.burn_time_min || m.burn_time_max > 60000)
    FailMaterial(i, "burn_time", "burn_time must be 0 <= min <= max <= 60000 steps");
  if (m.life_min < 0 || m.life_max < m.life_min || m.life_max > 60000)
    FailMaterial(i, "life", "life must be 0 <= min <= max <= 60000 steps");
  if (m.life_max > 0 && m.kind != Kind::kGas && m.kind != Kind::kFire)
    FailMaterial(i, "life", "only gases and fire have a life");
  if (m.cure_time > 0 && m.kind != Kind::kLiquid) FailMaterial(i, "cure_time", "only liquids cure");
  if (m.cure_time > 0 && m.cures_into.empty())
    FailMaterial(i, "cures_into", "cure_time needs cures_into");
  if (m.flammability > 0.0f && (m.kind == Kind::kEmpty || m.kind == Kind::kFire))
    FailMaterial(i, "flammability", "empty and fire cannot burn");
}

// The behaviour's name, parsed once here; its own checks are in its rule file.
void Compiler::CheckBehavior(int i) {
  const MaterialDef& m = Def(i);
  const std::optional<Behavior> parsed = detail::ParseBehavior(m.behavior);
  if (!parsed)
    FailMaterial(i, "behavior",
                 "unknown behavior \"" + m.behavior + "\" (" + detail::BehaviorNames() + ")");
  behaviors_[static_cast<size_t>(i)] = *parsed;
  if (*parsed != Behavior::kNone)
    if (const detail::BehaviorProblem bad = detail::RuleOf(*parsed).check(m); !bad.what.empty())
      FailMaterial(i, bad.key, bad.what);
  if (m.breaks_above < kNoPressure && m.kind != Kind::kStatic)
    FailMaterial(i, "breaks_above", "only static materials break under pressure");
}

// Its temperatures: each within the scale, its changes of phase and ignition not reached by a
// new particle.
void Compiler::CheckHeat(int i) const {
  const MaterialDef& m = Def(i);
  auto degrees = [&](const char* key, float v) {
    if (!(v >= kMinTemperature && v <= kMaxTemperature))
      FailMaterial(i, key, std::string(key) + " must be between -273 and 9999 degrees C");
  };
  degrees("temperature", m.temperature);
  if (!(m.heat_capacity > 0.0f && m.heat_capacity <= 100.0f))
    FailMaterial(i, "heat_capacity", "heat_capacity must be above 0 and at most 100");
  if (m.holds_temperature && m.kind != Kind::kStatic)
    FailMaterial(i, "holds_temperature", "only static materials hold their temperature");
  const bool hot = m.hot_at < kNoTemperature;
  const bool cold = m.cold_at > -kNoTemperature;
  if (hot) degrees("hot_at", m.hot_at);
  if (cold) degrees("cold_at", m.cold_at);
  if (hot != !m.hot_into.empty()) FailMaterial(i, "hot_into", "hot_at and hot_into go together");
  if (cold != !m.cold_into.empty())
    FailMaterial(i, "cold_into", "cold_at and cold_into go together");
  if (!m.hot_emits.empty() && !hot) FailMaterial(i, "hot_emits", "hot_emits needs hot_at");
  if (!(m.hot_latent >= 0.0f && m.hot_latent <= 5000.0f))
    FailMaterial(i, "hot_latent", "hot_latent must be between 0 and 5000 degrees");
  if (!(m.cold_latent >= 0.0f && m.cold_latent <= 5000.0f))
    FailMaterial(i, "cold_latent", "cold_latent must be between 0 and 5000 degrees");
  if (hot && cold && !(m.cold_at < m.hot_at))
    FailMaterial(i, "cold_at", "cold_at must be below hot_at");
  if (hot && !(m.temperature < m.hot_at + m.hot_latent))
    FailMaterial(i, "temperature",
                 "a new particle would change at once: temperature reaches hot_at");
  if (cold && !(m.temperature > m.cold_at - m.cold_latent))
    FailMaterial(i, "temperature",
                 "a new particle would change at once: temperature reaches cold_at");
  if (m.ignites_at < kNoTemperature) {
    degrees("ignites_at", m.ignites_at);
    if (m.flammability <= 0.0f && behaviors_[static_cast<size_t>(i)] != Behavior::kExplode)
      FailMaterial(i, "ignites_at", "only what burns has an ignition point (flammability above 0)");
    if (!(m.temperature < m.ignites_at))
      FailMaterial(i, "temperature",
                   "a new particle would catch fire at once: temperature reaches ignites_at");
  }
  if (m.burn_temperature != 0.0f) degrees("burn_temperature", m.burn_temperature);
}

// What carries a pulse, and a switch's pair of materials.
void Compiler::CheckCharge(int i) const {
  const MaterialDef& m = Def(i);
  if (m.conducts > 0.0f &&
      (m.kind == Kind::kEmpty || m.kind == Kind::kGas || m.kind == Kind::kFire))
    FailMaterial(i, "conducts", "only static materials, powders and liquids conduct");
  if (m.toggled_by.empty() != m.toggles_into.empty())
    FailMaterial(i, "toggles_into", "toggled_by and toggles_into go together");
}

int Compiler::Product(Where where, int index, const char* key, const std::string& name) const {
  if (name.empty()) return -1;
  auto it = by_name_.find(name);
  if (it == by_name_.end())
    Fail(where, index, key, std::string(key) + ": unknown material \"" + name + "\"");
  return it->second;
}

// [SECTION] Props

// Each material's row, in stages that look up what it turns into in the order the stages go, so
// that the first unknown product named is the one reported. Then the edge of the world: it never
// moves, never burns, never reacts, and nothing enters it.
void Compiler::Props() {
  tables_->count = n_;
  for (int i = 0; i < n_ && fire_ < 0; ++i)
    if (Def(i).kind == Kind::kFire) fire_ = i;
  for (int i = 0; i < n_; ++i) {
    MotionProps(i);
    BurningProps(i);
    SolidProps(i);
    HeatProps(i);
    ChargeProps(i);
    AirProps(i);
  }
  detail::Props& edge = tables_->props[kEdge];
  edge = detail::Props{};
  edge.kind = Kind::kStatic;
  edge.density = 1e9f;
  tables_->fire = static_cast<uint8_t>(std::max(fire_, 0));
  tables_->reach = reach_ + 1;
}

// How it falls, slides, spreads and settles, and so how far a rule may reach.
void Compiler::MotionProps(int i) {
  const MaterialDef& m = Def(i);
  detail::Props& p = P(i);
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
  p.slide = m.kind == Kind::kPowder ? ToChance(detail::kPowderSlide) : ToChance(1.0f - m.viscosity);
  p.settle_time = static_cast<uint8_t>(m.settle_time);
  p.cure_time = static_cast<uint8_t>(m.cure_time);
  p.calm_limit = static_cast<uint8_t>(std::max(m.settle_time, m.cure_time));
  p.cures_into = ProductOrEmpty(i, "cures_into", m.cures_into);
  const int fall_cells = (p.terminal + 3) / 4;
  reach_ = std::max({reach_, fall_cells, static_cast<int>(p.dispersion)});
}

// How it catches fire, burns and what it leaves; how long a gas lives and what it leaves.
void Compiler::BurningProps(int i) {
  const MaterialDef& m = Def(i);
  detail::Props& p = P(i);
  p.flammable = m.flammability > 0.0f;
  p.behavior = behaviors_[static_cast<size_t>(i)];
  p.rate = ToChance(m.rate);
  p.flammability = ToChance(m.flammability);
  p.flames = ToChance(m.flames);
  if (p.flammable && fire_ < 0)
    Fail(Where::kMaterial, i, "flammability",
         "material \"" + m.name + "\" burns, but no material is of kind fire");
  // A burn has no memory: each step it burns with air it may end, so that a particle put out
  // and lit again has no fresh store of heat to give, and on average it burns (and gives off
  // burn_heat) for the middle of its burn time.
  const float burn_steps =
      std::max(1.0f, 0.5f * static_cast<float>(m.burn_time_min + m.burn_time_max));
  p.burn_out = ToChance(1.0f / burn_steps);
  p.burns_into = ProductOrEmpty(i, "burns_into", m.burns_into);
  if (p.flammable) {
    // What it holds, given off evenly over the mean length of a burn.
    const float heat = m.burn_heat > 0.0f ? m.burn_heat : m.heat_capacity * m.burn_temperature;
    p.burn_heat = heat / burn_steps;
  }
  const int life_scale = TickScale(m.life_max);
  p.life_min = static_cast<uint8_t>(m.life_max > 0 ? std::max(1, m.life_min / life_scale) : 0);
  p.life_max =
      static_cast<uint8_t>(m.life_max > 0 ? std::max<int>(p.life_min, m.life_max / life_scale) : 0);
  p.life_tick = ToChance(1.0f / static_cast<float>(life_scale));
  p.decays_into = ProductOrEmpty(i, "decays_into", m.decays_into);
  p.decay_yield = ToChance(m.decay_yield);
  p.burn_yield = ToChance(m.burn_yield);
}

// Whether it is a rigid solid, what holds it up and how it breaks.
void Compiler::SolidProps(int i) {
  const MaterialDef& m = Def(i);
  detail::Props& p = P(i);
  p.rigid = m.rigid && m.kind == Kind::kStatic;
  // A static material that is not rigid never moves: it holds up what rests on it, as a wall
  // does, whether the file says so or not.
  p.anchored = m.anchored || (m.kind == Kind::kStatic && !p.rigid);
  if (!m.crumbles_into.empty())
    p.crumbles_into = ProductOrEmpty(i, "crumbles_into", m.crumbles_into);
  p.shatter_speed = p.rigid ? m.shatter_speed : 0.0f;
}

// Its heat, its changes of phase (past their latent heat) and what puts out fire.
void Compiler::HeatProps(int i) {
  const MaterialDef& m = Def(i);
  detail::Props& p = P(i);
  p.temperature = m.temperature;
  p.capacity = m.heat_capacity;
  p.holds = m.holds_temperature;
  p.ambient = m.ambient_rate;
  if (m.hot_at < kNoTemperature) {
    p.hot_at = m.hot_at + m.hot_latent;
    p.hot_latent = m.hot_latent;
    p.hot_into = static_cast<uint8_t>(Product(i, "hot_into", m.hot_into));
    p.hot_emits = ProductOrEmpty(i, "hot_emits", m.hot_emits);
  }
  if (m.cold_at > -kNoTemperature) {
    p.cold_at = m.cold_at - m.cold_latent;
    p.cold_latent = m.cold_latent;
    p.cold_into = static_cast<uint8_t>(Product(i, "cold_into", m.cold_into));
  }
  p.ignites_at = m.ignites_at;
  p.burn_temperature = m.burn_temperature;
  p.quenches = ToChance(m.quenches);
}

// How it carries a pulse, and the switch it is part of.
void Compiler::ChargeProps(int i) {
  const MaterialDef& m = Def(i);
  detail::Props& p = P(i);
  p.conducts = ToChance(m.conducts);
  p.spark_heat = m.spark_heat;
  if (const int from = Product(i, "no_spark_from", m.no_spark_from); from >= 0)
    p.no_spark_from = static_cast<uint8_t>(from);
  if (const int by = Product(i, "toggled_by", m.toggled_by); by >= 0) {
    p.toggled_by = static_cast<uint8_t>(by);
    p.toggles_into = static_cast<uint8_t>(Product(i, "toggles_into", m.toggles_into));
  }
  p.makes_charge = p.behavior == Behavior::kBattery || p.behavior == Behavior::kSpark;
  if (p.toggled_by != kEdge) P(p.toggled_by).flips_switches = true;
}

// What it is to the air: whether it blocks it, drives it or is carried by it, and what the
// air's pressure breaks.
void Compiler::AirProps(int i) {
  const MaterialDef& m = Def(i);
  detail::Props& p = P(i);
  if (p.behavior == Behavior::kExplode) {
    // A blast reads and writes far, but whether it happens depends on the exploding particle
    // alone (it burns), and it marks what it writes itself: it adds nothing to the reach.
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
    p.breaks_into = ProductOrEmpty(i, "breaks_into", m.breaks_into);
    tables_->least_break = std::min(tables_->least_break, m.breaks_above);
  }
  p.fan_speed = m.fan_speed;
  p.hot_pressure = m.hot_pressure / 100.0f;
  p.blast_pressure = m.blast_pressure;
}

// [SECTION] Heat

// Heat exchange: the pair's conductance is the harmonic mean of their conductivities (heat
// crosses both halves in series), at most a quarter of the difference per step so that a cell
// with four neighbours never overshoots; each side moves by the other's share of the capacity.
// Then the temperatures past which each material has something to do, and its latent bands.
void Compiler::Heat() {
  detail::Tables& t = *tables_;
  t.heat_a.assign(256 * 256, 0.0f);
  t.heat_b.assign(256 * 256, 0.0f);
  for (int a = 0; a < n_; ++a)
    for (int b = 0; b < n_; ++b) {
      const float ka = Def(a).conductivity, kb = Def(b).conductivity;
      if (ka <= 0.0f || kb <= 0.0f) continue;
      const float f = 0.25f * 2.0f * ka * kb / (ka + kb);
      const float ca = Def(a).heat_capacity, cb = Def(b).heat_capacity;
      t.heat_a[static_cast<size_t>(a * 256 + b)] = f * cb / (ca + cb);
      t.heat_b[static_cast<size_t>(a * 256 + b)] = f * ca / (ca + cb);
    }
  t.heat_lo.fill(-kNoTemperature * 2);
  t.heat_hi.fill(kNoTemperature * 2);
  for (int i = 0; i < n_; ++i) {
    const detail::Props& p = P(i);
    float lo = p.cold_at, hi = p.hot_at;
    if (p.flammable || p.behavior == Behavior::kExplode) hi = std::min(hi, p.ignites_at);
    if (p.holds || p.ambient > 0.0f) {
      lo = std::nextafter(p.temperature, -kNoTemperature);
      hi = std::nextafter(p.temperature, kNoTemperature);
    }
    t.heat_lo[static_cast<size_t>(i)] = lo;
    t.heat_hi[static_cast<size_t>(i)] = hi;
    detail::Tables::Latent& l = t.latent[static_cast<size_t>(i)];
    if (p.hot_latent > 0.0f) l.hot_from = p.hot_at - p.hot_latent, l.hot_to = p.hot_at;
    if (p.cold_latent > 0.0f) l.cold_from = p.cold_at + p.cold_latent, l.cold_to = p.cold_at;
  }
  Blasts();
}

// The cells of a blast of each radius, furthest first.
void Compiler::Blasts() {
  tables_->blasts.assign(11, {});
  for (int r = 1; r <= 10; ++r) {
    auto& cells = tables_->blasts[static_cast<size_t>(r)];
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx)
        if (dx * dx + dy * dy <= r * r + r && (dx || dy))
          cells.emplace_back(static_cast<int8_t>(dx), static_cast<int8_t>(dy));
    std::stable_sort(cells.begin(), cells.end(), [](auto p, auto q) {
      return p.first * p.first + p.second * p.second > q.first * q.first + q.second * q.second;
    });
  }
}

// [SECTION] Motion

void Compiler::Motion() {
  detail::Tables& t = *tables_;
  t.sink.assign(256 * 256, detail::kNever);
  t.rise.assign(256 * 256, detail::kNever);
  for (int a = 0; a < n_; ++a) {
    if (!Movable(P(a).kind) && P(a).kind != Kind::kFire) continue;
    for (int b = 0; b < n_; ++b) {
      if (!P(b).fluid || a == b) continue;
      const detail::Displacement move =
          detail::DisplaceChances(P(a), P(b), Def(b).viscosity, Def(a).quenches > 0.0f);
      t.sink[static_cast<size_t>(a * 256 + b)] = ToChance(move.sink);
      t.rise[static_cast<size_t>(a * 256 + b)] = ToChance(move.rise);
    }
  }
}

// [SECTION] Reactions

void Compiler::Reactions() {
  tables_->reactions.assign(static_cast<size_t>(n_), {});
  tables_->at_rest.assign(static_cast<size_t>(n_), {});
  for (int r = 0; r < static_cast<int>(reactions_.size()); ++r) AddReaction(r);
}

void Compiler::AddReaction(int r) {
  detail::Tables& t = *tables_;
  const ReactionDef& d = reactions_[static_cast<size_t>(r)];
  auto fail = [&](const char* key, const std::string& what) {
    Fail(Where::kReaction, r, key, what);
  };
  const int a = Product(Where::kReaction, r, "a", d.a);
  const int b = Product(Where::kReaction, r, "b", d.b);
  if (a < 0) fail("a", "reaction needs a material a");
  if (b < 0) fail("b", "reaction needs a material b");
  if (!(d.chance >= 0.0f && d.chance <= 1.0f)) fail("chance", "chance must be between 0 and 1");
  if (a == 0) fail("a", "empty cannot react");
  if (d.at_rest && P(a).kind != Kind::kPowder)
    fail("at_rest", "an at_rest reaction needs a powder as a");
  for (const auto* lists : {&t.reactions, &t.at_rest})
    for (const detail::Reaction& other : (*lists)[static_cast<size_t>(a)])
      if (other.b == b)
        fail("b", "a reaction of \"" + d.a + "\" with \"" + d.b + "\" is already defined");
  detail::Reaction rx;
  rx.b = static_cast<uint8_t>(b);
  rx.a_into = static_cast<int16_t>(Product(Where::kReaction, r, "a_into", d.a_into));
  rx.b_into = static_cast<int16_t>(Product(Where::kReaction, r, "b_into", d.b_into));
  rx.chance = ToChance(d.chance);
  if (!(d.b_into_chance >= 0.0f && d.b_into_chance <= 1.0f))
    fail("b_into_chance", "b_into_chance must be between 0 and 1");
  rx.b_chance = ToChance(d.b_into_chance);
  if (!(d.min_temperature <= d.max_temperature))
    fail("min_temperature", "min_temperature must not be above max_temperature");
  rx.min_t = d.min_temperature;
  rx.max_t = d.max_temperature;
  (d.at_rest ? t.at_rest : t.reactions)[static_cast<size_t>(a)].push_back(rx);
  if (d.at_rest) return;  // the powder still sinks, and reacts where it settles
  P(a).reactive = true;
  // Materials that react meet at their contact; they never pass through each other. But a flame
  // is a hot gas: what is heavier falls into it (water poured on a fire falls through the flames
  // and quenches them as it goes).
  if (P(a).kind == Kind::kFire || P(b).kind == Kind::kFire) return;
  for (size_t i : {static_cast<size_t>(a * 256 + b), static_cast<size_t>(b * 256 + a)})
    t.sink[i] = t.rise[i] = detail::kNever;
}

// [SECTION] Lookups

// The bytes a material is read by in the hottest loops (a liquid's spread, the air, the
// bodies' outline), and the plain movers the sweep updates without their rule.
void Compiler::Lookups() {
  detail::Tables& t = *tables_;
  for (size_t i = 0; i < 256; ++i) {
    const detail::Props& p = t.props[i];
    t.stops_spread[i] = !p.airy;
    t.air_read[i] =
        static_cast<uint8_t>((p.kind == Kind::kLiquid ? detail::Tables::kAirLiquid : 0) |
                             (p.air == detail::AirRole::kBlocks ? detail::Tables::kAirBlocks : 0) |
                             (p.air == detail::AirRole::kFan ? detail::Tables::kAirFan : 0));
    t.body_read[i] = p.kind == Kind::kStatic   ? detail::Tables::kBodyStatic
                     : p.kind == Kind::kPowder ? detail::Tables::kBodyPowder
                                               : detail::Tables::kBodyNever;
    t.body_write[i] = static_cast<uint8_t>((p.fan_speed > 0 ? detail::Tables::kBodyFan : 0) |
                                           (p.makes_charge ? detail::Tables::kBodyCharges : 0));
  }
  t.mover.fill(Kind::kEmpty);
  for (int i = 1; i < n_; ++i) {
    const detail::Props& p = P(i);
    if (p.kind == Kind::kStatic && p.shatter_speed > 0 &&
        (t.least_shatter == 0 || p.shatter_speed < t.least_shatter))
      t.least_shatter = p.shatter_speed;
    if ((p.kind == Kind::kPowder || p.kind == Kind::kLiquid) && !p.reactive &&
        p.behavior == Behavior::kNone && t.Sink(static_cast<uint8_t>(i), 0) == detail::kAlways)
      t.mover[static_cast<size_t>(i)] = p.kind;
  }
}

}  // namespace

MaterialTable::MaterialTable(std::vector<MaterialDef> materials, std::vector<ReactionDef> reactions)
    : defs_(std::move(materials)), reactions_(std::move(reactions)) {
  tables_ = Compiler(defs_, reactions_).Run();
}

}  // namespace sandfall
