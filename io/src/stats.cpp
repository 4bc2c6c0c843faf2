// The figures of a world as one JSON object, the same from `sandfall run` and the window, and
// how sandfall reads a whole number.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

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

namespace {

/// The shortest decimal that reads back as exactly `v` (a finite float), as JSON writes it.
std::string ShortestFloat(float v) {
  char buf[32];
  for (int digits = 1; digits <= 9; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, static_cast<double>(v));
    if (std::strtof(buf, nullptr) == v) break;
  }
  return buf;
}

}  // namespace

// Written out by hand rather than built as a JSON value: the C API hands it out, and must be able
// to fail for want of memory without aborting, which a JSON library's value cannot promise (its
// destructor may take memory: nlohmann/json#5135). Material names are lower-case letters, digits
// and _, so need no escaping.
std::string StatsJson(const World& world) {
  std::string j = "{\"width\":" + std::to_string(world.Width()) +
                  ",\"height\":" + std::to_string(world.Height()) +
                  ",\"steps\":" + std::to_string(world.StepCount()) +
                  ",\"seed\":" + std::to_string(world.Seed()) + ",\"hash\":\"" +
                  HashHex(world.Hash()) + "\",\"counts\":{";
  const std::vector<int64_t> n = world.Counts();
  for (int id = 0; id < world.Materials().Size(); ++id)
    j += (id == 0 ? "\"" : ",\"") + world.Materials().Def(id).name +
         "\":" + std::to_string(n[static_cast<size_t>(id)]);
  // The air (docs/air.md): the chunks its last step updated, and its strongest pressure and
  // wind, read at each air cell (a sixteenth of the cells).
  float pressure = 0.0f, wind = 0.0f;
  for (int y = 0; y < world.Height(); y += kAirCell)
    for (int x = 0; x < world.Width(); x += kAirCell) {
      const AirSample a = world.AirAt(x, y);
      pressure = std::max(pressure, std::abs(a.pressure));
      wind = std::max(wind, std::sqrt(a.wind_x * a.wind_x + a.wind_y * a.wind_y));
    }
  j += "},\"air\":{\"chunks_awake\":" + std::to_string(world.LastStepStats().air_chunks_awake) +
       ",\"max_pressure\":" + ShortestFloat(pressure) + ",\"max_wind\":" + ShortestFloat(wind);
  // Cells carrying a pulse, and cells resting after one (docs/electricity.md).
  int64_t pulse = 0, resting = 0;
  for (int y = 0; y < world.Height(); ++y)
    for (int x = 0; x < world.Width(); ++x) {
      const Charge q = world.ChargeAt(x, y);
      pulse += q == Charge::kPulse;
      resting += q == Charge::kResting;
    }
  return j + "},\"charge\":{\"pulse\":" + std::to_string(pulse) +
         ",\"resting\":" + std::to_string(resting) + "}}";
}

}  // namespace sandfall::io
