// `sandfall materials`: the material table, as a text table or as JSON with every field.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.h"
#include "sandfall/io.h"
#include "sandfall/material_keys.h"

namespace sandfall::cli {

void AddMaterials(CLI::App& app, MaterialsOptions& o) {
  CLI::App* cmd = app.add_subcommand("materials", "List the materials and reactions");
  cmd->add_flag("--json", o.json, "print a JSON array with every field of every material");
  cmd->add_flag("--keys", o.keys, "print the table of material keys as docs/materials.md has it");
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

/// The value of key `k` of `m`, as the materials file would write it.
nlohmann::ordered_json Value(const MaterialKey& k, const MaterialDef& m) {
  switch (k.type) {
    case KeyType::kText:
    case KeyType::kMaterial:
    case KeyType::kBehavior:
      return m.*k.text;
    case KeyType::kColor:
      return io::ColorHex(m.*k.color);
    case KeyType::kKind:
      return io::KindName(m.*k.kind);
    case KeyType::kNumber:
      return m.*k.number;
    case KeyType::kDegrees:
      return Degrees(m.*k.number);
    case KeyType::kWhole:
      return m.*k.whole;
    case KeyType::kRange:
      return Range(m.*k.whole, m.*k.whole_max);
    case KeyType::kFlag:
      return m.*k.flag;
  }
  return nullptr;
}

}  // namespace

int Materials(const MaterialsOptions& o) {
  if (o.keys) {
    std::cout << MaterialKeysMarkdown();
    return 0;
  }
  auto table = o.materials.empty() ? io::DefaultMaterials() : io::LoadMaterials(o.materials);
  if (o.json) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (int id = 0; id < table->Size(); ++id) {
      const MaterialDef& m = table->Def(id);
      nlohmann::ordered_json j;
      j["id"] = id;
      for (const MaterialKey& k : MaterialKeys()) j[std::string(k.name)] = Value(k, m);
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
