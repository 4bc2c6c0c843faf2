// The figures of a world as one JSON object, the same from `sandfall run` and the window.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "sandfall/io.h"

namespace sandfall::io {

std::string HashHex(uint64_t hash) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(hash));
  return buf;
}

std::string StatsJson(const World& world) {
  nlohmann::ordered_json j;
  j["width"] = world.Width();
  j["height"] = world.Height();
  j["steps"] = world.StepCount();
  j["seed"] = world.Seed();
  j["hash"] = HashHex(world.Hash());
  nlohmann::ordered_json counts = nlohmann::ordered_json::object();
  const std::vector<int64_t> n = world.Counts();
  for (int id = 0; id < world.Materials().Size(); ++id)
    counts[world.Materials().Def(id).name] = n[static_cast<size_t>(id)];
  j["counts"] = counts;
  return j.dump();
}

}  // namespace sandfall::io
