// The figures of a world as one JSON object, the same from `sandfall run` and the window, and
// how sandfall reads a whole number.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "sandfall/io.h"

namespace sandfall::io {

bool IsDecimal(std::string_view text) {
  return !text.empty() && text.find_first_not_of("0123456789") == std::string_view::npos;
}

bool ParseDecimal(std::string_view text, uint64_t max, uint64_t& out) {
  if (!IsDecimal(text)) return false;
  uint64_t v = 0;
  for (char c : text) {
    const uint64_t digit = static_cast<uint64_t>(c - '0');
    if (digit > max || v > (max - digit) / 10) return false;  // v * 10 + digit > max
    v = v * 10 + digit;
  }
  out = v;
  return true;
}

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
  // The air (docs/air.md): the chunks its last step updated, and its strongest pressure and
  // wind, read at each air cell (a sixteenth of the cells).
  float pressure = 0.0f, wind = 0.0f;
  for (int y = 0; y < world.Height(); y += kAirCell)
    for (int x = 0; x < world.Width(); x += kAirCell) {
      const AirSample a = world.AirAt(x, y);
      pressure = std::max(pressure, std::abs(a.pressure));
      wind = std::max(wind, std::sqrt(a.wind_x * a.wind_x + a.wind_y * a.wind_y));
    }
  j["air"] = {{"chunks_awake", world.LastStepStats().air_chunks_awake},
              {"max_pressure", pressure},
              {"max_wind", wind}};
  // Cells carrying a pulse, and cells resting after one (docs/electricity.md).
  int64_t pulse = 0, resting = 0;
  for (int y = 0; y < world.Height(); ++y)
    for (int x = 0; x < world.Width(); ++x) {
      const Charge q = world.ChargeAt(x, y);
      pulse += q == Charge::kPulse;
      resting += q == Charge::kResting;
    }
  j["charge"] = {{"pulse", pulse}, {"resting", resting}};
  return j.dump();
}

}  // namespace sandfall::io
