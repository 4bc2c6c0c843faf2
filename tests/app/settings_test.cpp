// The player's settings: where they live (XDG), what they hold, and a broken line costing only
// its own setting, with a warning that names the file and the line.
#include "settings.h"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "temp_dir.h"

namespace sandfall::app {
namespace {

TEST(Settings, LiveInTheXdgConfigFolderOrUnderHome) {
  const char* old_xdg = std::getenv("XDG_CONFIG_HOME");
  const std::string keep = old_xdg ? old_xdg : "";
  const char* old_home = std::getenv("HOME");
  const std::string keep_home = old_home ? old_home : "";
  ::setenv("XDG_CONFIG_HOME", "/tmp/somewhere", 1);
  EXPECT_EQ(SettingsPath(), "/tmp/somewhere/sandfall/settings.ini");
  ::setenv("XDG_CONFIG_HOME", "relative/is/ignored", 1);
  ::setenv("HOME", "/home/player", 1);
  EXPECT_EQ(SettingsPath(), "/home/player/.config/sandfall/settings.ini");
  ::unsetenv("HOME");
  EXPECT_EQ(SettingsPath(), "") << "nowhere to keep them: the game goes on without";
  if (old_xdg)
    ::setenv("XDG_CONFIG_HOME", keep.c_str(), 1);
  else
    ::unsetenv("XDG_CONFIG_HOME");
  if (old_home) ::setenv("HOME", keep_home.c_str(), 1);
}

TEST(Settings, SurviveARoundTripThroughTheFile) {
  test::TempDir dir;
  Settings s;
  s.window_w = 1100, s.window_h = 700;
  s.brush_radius = 17, s.brush_square = true, s.density = 0.35f;
  s.rate = 120;
  s.folder = "/some/where with spaces";
  s.sound = false;
  s.hotbar = {"lava", "water", "sand"};
  const std::string path = dir.path() + "/sandfall/settings.ini";
  SaveSettings(path, s);
  std::vector<std::string> warnings;
  const Settings back = LoadSettings(path, &warnings);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(back.window_w, 1100);
  EXPECT_EQ(back.window_h, 700);
  EXPECT_EQ(back.brush_radius, 17);
  EXPECT_TRUE(back.brush_square);
  EXPECT_FLOAT_EQ(back.density, 0.35f);
  EXPECT_EQ(back.rate, 120);
  EXPECT_EQ(back.folder, "/some/where with spaces");
  EXPECT_FALSE(back.sound);
  EXPECT_EQ(back.hotbar, (std::vector<std::string>{"lava", "water", "sand"}));
  std::remove(path.c_str());
  ::rmdir((dir.path() + "/sandfall").c_str());
}

TEST(Settings, AMissingFileGivesTheDefaults) {
  const Settings s = LoadSettings("/nonexistent/sandfall/settings.ini");
  EXPECT_EQ(s.window_w, 0);
  EXPECT_EQ(s.brush_radius, 6);
  EXPECT_EQ(s.rate, 60);
  EXPECT_TRUE(s.sound);
}

TEST(Settings, ABrokenLineKeepsItsDefaultAndIsNamed) {
  std::vector<std::string> warnings;
  const Settings s = ParseSettings(
      "# mine\nbrush = 9 round 0.5\nrate = fast\nwindow = 10 10\nsound = on\nnonsense\ncolour = "
      "3\n",
      "cfg.ini", &warnings);
  EXPECT_EQ(s.brush_radius, 9);
  EXPECT_EQ(s.rate, 60);
  EXPECT_EQ(s.window_w, 0);
  ASSERT_EQ(warnings.size(), 4u);
  EXPECT_EQ(warnings[0].rfind("cfg.ini:3: rate: ", 0), 0u) << warnings[0];
  EXPECT_EQ(warnings[1].rfind("cfg.ini:4: window: ", 0), 0u) << warnings[1];
  EXPECT_EQ(warnings[2].rfind("cfg.ini:6: ", 0), 0u) << warnings[2];
  EXPECT_EQ(warnings[3].rfind("cfg.ini:7: colour: unknown setting", 0), 0u) << warnings[3];
}

TEST(Settings, NumbersWithSomethingAfterThemAreRefused) {
  std::vector<std::string> warnings;
  const Settings s = ParseSettings("rate = 30 please\nbrush = 4 round 0.5 extra\n", "x", &warnings);
  EXPECT_EQ(s.rate, 60);
  EXPECT_EQ(s.brush_radius, 6);
  EXPECT_EQ(warnings.size(), 2u);
}

}  // namespace
}  // namespace sandfall::app
