// The player's settings, kept between runs in the XDG config folder
// ($XDG_CONFIG_HOME/sandfall/settings.ini, or ~/.config/sandfall/settings.ini). No SDL.
#pragma once

#include <string>
#include <vector>

namespace sandfall::app {

struct Settings {
  int window_w = 0, window_h = 0;  // 0: as fits the world and the screen
  int brush_radius = 6;            // cells, 0..64
  bool brush_square = false;
  float density = 0.6f;  // 0.05..1
  int rate = 60;         // steps per second, 1..240, or 0 for as fast as it goes
  std::string folder;    // where files were last opened or saved ("" = the working folder)
  bool sound = true;
  std::vector<std::string> hotbar;  // material names on keys 1..9
};

/// The settings file's path, from $XDG_CONFIG_HOME (if set and absolute) or $HOME; "" if
/// neither is set.
std::string SettingsPath();
/// Parses a settings file's text. A line that cannot be read keeps the default for its key and
/// adds a warning ("NAME:LINE: key: what is wrong") to `warnings`.
Settings ParseSettings(const std::string& text, const std::string& name,
                       std::vector<std::string>* warnings = nullptr);
std::string FormatSettings(const Settings& s);
/// Reads the settings file; a missing file gives the defaults, a broken line a warning.
Settings LoadSettings(const std::string& path, std::vector<std::string>* warnings = nullptr);
/// Writes the settings file (and its folder) atomically; throws io::Error on failure.
void SaveSettings(const std::string& path, const Settings& s);

}  // namespace sandfall::app
