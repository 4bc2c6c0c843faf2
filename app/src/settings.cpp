// Settings: a small "key = value" text file, read leniently (the player's own file, written by
// the game: a bad line costs only that setting) and written atomically.
#include "settings.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "sandfall/io.h"

namespace sandfall::app {
namespace {

std::string Trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const size_t b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

/// Reads exactly the numbers a value should hold, and nothing after them.
template <typename... T>
bool ReadAll(const std::string& value, T&... out) {
  std::istringstream in(value);
  (in >> ... >> out);
  std::string rest;
  return !in.fail() && !(in >> rest);
}

}  // namespace

std::string SettingsPath() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  if (xdg && xdg[0] == '/') return std::string(xdg) + "/sandfall/settings.ini";
  const char* home = std::getenv("HOME");
  if (home && home[0]) return std::string(home) + "/.config/sandfall/settings.ini";
  return "";
}

Settings ParseSettings(const std::string& text, const std::string& name,
                       std::vector<std::string>* warnings) {
  Settings s;
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    line = Trim(line);
    if (line.empty() || line[0] == '#') continue;
    const size_t eq = line.find('=');
    auto warn = [&](const std::string& key, const std::string& what) {
      if (warnings)
        warnings->push_back(name + ":" + std::to_string(number) + ": " + key + ": " + what);
    };
    if (eq == std::string::npos) {
      warn(line, "expected key = value");
      continue;
    }
    const std::string key = Trim(line.substr(0, eq)), value = Trim(line.substr(eq + 1));
    if (key == "window") {
      int w, h;
      if (ReadAll(value, w, h) && w >= 320 && h >= 240 && w <= 16384 && h <= 16384)
        s.window_w = w, s.window_h = h;
      else
        warn(key, "expected a width and a height in pixels, e.g. 1280 800");
    } else if (key == "brush") {
      int radius;
      std::string shape;
      float density;
      if (ReadAll(value, radius, shape, density) && radius >= 0 && radius <= 64 &&
          (shape == "round" || shape == "square") && density >= 0.05f && density <= 1.0f)
        s.brush_radius = radius, s.brush_square = shape == "square", s.density = density;
      else
        warn(key, "expected a size 0..64, round or square, and a density 0.05..1");
    } else if (key == "rate") {
      int rate;
      if (ReadAll(value, rate) && rate >= 0 && rate <= 240)
        s.rate = rate;
      else
        warn(key, "expected steps per second, 1..240, or 0 for as fast as it goes");
    } else if (key == "folder") {
      s.folder = value;
    } else if (key == "sound") {
      if (value == "on" || value == "off")
        s.sound = value == "on";
      else
        warn(key, "expected on or off");
    } else if (key == "hotbar") {
      std::istringstream in(value);
      std::string material;
      s.hotbar.clear();
      while (in >> material && s.hotbar.size() < 9) s.hotbar.push_back(material);
    } else {
      warn(key, "unknown setting");
    }
  }
  return s;
}

std::string FormatSettings(const Settings& s) {
  std::ostringstream out;
  out << "# sandfall's settings, written when the game closes\n";
  if (s.window_w > 0 && s.window_h > 0)
    out << "window = " << s.window_w << " " << s.window_h << "\n";
  char density[16];
  std::snprintf(density, sizeof density, "%.2f", static_cast<double>(s.density));
  out << "brush = " << s.brush_radius << " " << (s.brush_square ? "square" : "round") << " "
      << density << "\n";
  out << "rate = " << s.rate << "\n";
  if (!s.folder.empty()) out << "folder = " << s.folder << "\n";
  out << "sound = " << (s.sound ? "on" : "off") << "\n";
  if (!s.hotbar.empty()) {
    out << "hotbar =";
    for (const std::string& m : s.hotbar) out << " " << m;
    out << "\n";
  }
  return out.str();
}

Settings LoadSettings(const std::string& path, std::vector<std::string>* warnings) {
  std::ifstream in(path);
  if (!in) return Settings{};
  std::ostringstream text;
  text << in.rdbuf();
  return ParseSettings(text.str().substr(0, 1 << 16), path, warnings);
}

void SaveSettings(const std::string& path, const Settings& s) {
  // Make the folders on the way (sandfall/, and .config/ itself on a fresh account).
  for (size_t slash = path.find('/', 1); slash != std::string::npos;
       slash = path.find('/', slash + 1)) {
    const std::string dir = path.substr(0, slash);
    if (::mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST)
      throw io::Error(io::Error::Kind::kSystem,
                      dir + ": cannot make the settings folder: " + std::strerror(errno));
  }
  const std::string text = FormatSettings(s);
  io::WriteFileAtomic(
      path, std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

}  // namespace sandfall::app
