// `sandfall materials`: the material table, as a text table or as JSON with every field.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.h"
#include "sandfall/io.h"

namespace sandfall::cli {

void AddMaterials(CLI::App& app, MaterialsOptions& o) {
  CLI::App* cmd = app.add_subcommand("materials", "List the materials and reactions");
  cmd->add_flag("--json", o.json, "print a JSON array with every field of every material");
  cmd->add_option("--materials", o.materials, "materials file to list instead of the built-in one");
}

namespace {

nlohmann::ordered_json Range(int lo, int hi) {
  return nlohmann::ordered_json::array({lo, hi});
}

/// A temperature threshold, or null for one that never happens.
nlohmann::ordered_json Degrees(float t) {
  return std::abs(t) >= kNoTemperature ? nlohmann::ordered_json() : nlohmann::ordered_json(t);
}

}  // namespace

int Materials(const MaterialsOptions& o) {
  auto table = o.materials.empty() ? io::DefaultMaterials() : io::LoadMaterials(o.materials);
  if (o.json) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (int id = 0; id < table->Size(); ++id) {
      const MaterialDef& m = table->Def(id);
      nlohmann::ordered_json j;
      j["id"] = id;
      j["name"] = m.name;
      j["color"] = io::ColorHex(m.color);
      j["kind"] = io::KindName(m.kind);
      j["density"] = m.density;
      j["description"] = m.description;
      j["shade"] = m.shade;
      j["glow"] = m.glow;
      j["terminal_speed"] = m.terminal_speed;
      j["dispersion"] = m.dispersion;
      j["viscosity"] = m.viscosity;
      j["friction"] = m.friction;
      j["settle_time"] = m.settle_time;
      j["flammability"] = m.flammability;
      j["burn_time"] = Range(m.burn_time_min, m.burn_time_max);
      j["flames"] = m.flames;
      j["burns_into"] = m.burns_into;
      j["burn_yield"] = m.burn_yield;
      j["life"] = Range(m.life_min, m.life_max);
      j["decays_into"] = m.decays_into;
      j["decay_yield"] = m.decay_yield;
      j["cure_time"] = m.cure_time;
      j["cures_into"] = m.cures_into;
      j["behavior"] = m.behavior;
      j["rate"] = m.rate;
      j["blast_radius"] = m.blast_radius;
      j["temperature"] = m.temperature;
      j["conductivity"] = m.conductivity;
      j["heat_capacity"] = m.heat_capacity;
      j["holds_temperature"] = m.holds_temperature;
      j["ambient_rate"] = m.ambient_rate;
      j["hot_at"] = Degrees(m.hot_at);
      j["hot_latent"] = m.hot_latent;
      j["hot_into"] = m.hot_into;
      j["hot_emits"] = m.hot_emits;
      j["cold_at"] = Degrees(m.cold_at);
      j["cold_latent"] = m.cold_latent;
      j["cold_into"] = m.cold_into;
      j["ignites_at"] = Degrees(m.ignites_at);
      j["burn_temperature"] = m.burn_temperature;
      nlohmann::ordered_json reactions = nlohmann::ordered_json::array();
      for (const ReactionDef& r : table->Reactions()) {
        if (r.a != m.name) continue;
        reactions.push_back({{"with", r.b},
                             {"into", r.a_into},
                             {"other_into", r.b_into},
                             {"chance", r.chance},
                             {"other_into_chance", r.b_into_chance},
                             {"min_temperature", Degrees(r.min_temperature)},
                             {"max_temperature", Degrees(r.max_temperature)},
                             {"at_rest", r.at_rest}});
      }
      j["reactions"] = reactions;
      out.push_back(j);
    }
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::printf("%-3s %-12s %-8s %-8s %10s  %s\n", "id", "name", "color", "kind", "density",
              "description");
  for (int id = 0; id < table->Size(); ++id) {
    const MaterialDef& m = table->Def(id);
    std::printf("%-3d %-12s %-8s %-8s %10g  %s\n", id, m.name.c_str(),
                io::ColorHex(m.color).c_str(), std::string(io::KindName(m.kind)).c_str(),
                static_cast<double>(m.density), m.description.c_str());
  }
  if (!table->Reactions().empty()) {
    std::printf("\nreactions (a next to b -> a', b' with a chance per step):\n");
    for (const ReactionDef& r : table->Reactions()) {
      // When it happens, beyond touching: a's temperature range, and whether a must be at rest.
      std::string when;
      char buf[64];
      if (r.min_temperature > -kNoTemperature) {
        std::snprintf(buf, sizeof buf, ", from %g C", static_cast<double>(r.min_temperature));
        when += buf;
      }
      if (r.max_temperature < kNoTemperature) {
        std::snprintf(buf, sizeof buf, ", up to %g C", static_cast<double>(r.max_temperature));
        when += buf;
      }
      if (r.at_rest) when += ", when a comes to rest";
      if (r.b_into_chance < 1.0f) {
        std::snprintf(buf, sizeof buf, ", %g %% of them change b",
                      static_cast<double>(r.b_into_chance) * 100.0);
        when += buf;
      }
      std::printf("  %s + %s -> %s + %s  (%g%s)\n", r.a.c_str(), r.b.c_str(),
                  r.a_into.empty() ? r.a.c_str() : r.a_into.c_str(),
                  r.b_into.empty() ? r.b.c_str() : r.b_into.c_str(), static_cast<double>(r.chance),
                  when.c_str());
    }
  }
  return 0;
}

}  // namespace sandfall::cli
