// The keymap's table, and looking a key up in it.
#include "sandfall/keymap.h"

#include <algorithm>
#include <cctype>
#include <sstream>

namespace sandfall::game {
namespace {

constexpr KeyBinding kBindings[] = {
    {"", kNoMods, "", "paint the selected material; held still, powders and liquids keep pouring",
     "left drag"},
    {"", kNoMods, "", "erase (or pick empty, the eraser, and paint)", "right drag"},
    {"", kNoMods, "", "a straight line", "shift + drag"},
    {"b", kNoMods, "brush", "brush"},
    {"l", kNoMods, "line", "line"},
    {"r", kNoMods, "rect", "rectangle"},
    {"f", kNoMods, "fill", "flood fill"},
    {"w", kNoMods, "wind",
     "wind brush: drag to blow the air the way and as fast as the pointer goes; held still, it "
     "keeps blowing that wind"},
    {"s", kNoMods, "spark",
     "spark brush: click or drag to spark the conductors under it; held still, it sparks them "
     "again as soon as they are ready"},
    {"d", kNoMods, "body",
     "body brush: what one stroke paints of a rigid solid (wood, ice, glass, metal, concrete) "
     "drops as one loose piece, which falls and tumbles"},
    {"t", kNoMods, "turn-fans",
     "turn the way a fan painted blows (an arrow at the cursor); painting fans over fans turns "
     "them"},
    {"t", kShift, "turn-fans-back", "turn it back"},
    {"", kNoMods, "", "brush size (0 to 64)", "wheel"},
    {"[", kNoMods, "smaller", "a smaller brush"},
    {"]", kNoMods, "larger", "a larger brush"},
    {"tab", kNoMods, "shape", "round or square brush"},
    {"1 2 3 4 5 6 7 8 9", kNoMods, "slot", "the materials on the keys (the last nine used)",
     "1 .. 9"},
    {"i", kNoMods, "pick", "eyedropper: take the material under the pointer"},
    {"/", kNoMods, "search", "search the materials (Enter takes the first)"},
    {"space", kNoMods, "pause", "pause or go on"},
    {".", kNoMods, "step", "one step"},
    {"c", kNoMods, "clear", "clear the world (keeps its size)"},
    {"n", kCtrl, "new", "a new world, of any size"},
    {"z", kCtrl, "undo",
     "undo (each stroke, clear, new world or open is one step; the step counter goes with it)"},
    {"y", kCtrl, "redo", "redo"},
    {"z", kCtrlShift, "redo", ""},
    {"s", kCtrl, "save", "save the world (or drop one on the window to open it)"},
    {"o", kCtrl, "open", "open a world, scene, replay or materials file"},
    {"s", kCtrlShift, "share", "share: a PNG of the world with the world inside"},
    {"h", kNoMods, "heat",
     "heat view: temperatures as colours, their legend under the world (again: back)"},
    {"v", kNoMods, "air",
     "air view: pressure as colours (red high, blue low), the wind as lines, the legend under the "
     "world"},
    {"e", kNoMods, "electric", "electric view: pulses yellow, cells resting after one blue"},
    {"m", kNoMods, "mute", "sound on or off"},
    {"f5", kNoMods, "reload", "reload the materials file, keeping the world"},
    {"f12", kNoMods, "screenshot", "screenshot (PNG)"},
    {"f9", kNoMods, "clip", "start or stop recording a GIF clip"},
    {"+ =", kNoMods, "zoom-in", "zoom in"},
    {"-", kNoMods, "zoom-out", "zoom out"},
    {"0", kNoMods, "fit", "zoom to fit"},
    {"", kNoMods, "", "zoom at the pointer", "ctrl + wheel"},
    {"", kNoMods, "", "pan", "middle drag"},
    {"f1 ?", kNoMods, "help", "these keys"},
    {"/", kShift, "help", ""},
    {"", kNoMods, "", "close these keys, a dialog or a list", "esc"},
    {"q", kCtrl, "quit", "quit (the window)"},
};

/// The place of `key` among the space-separated names of `keys`, or -1.
int PlaceIn(const char* keys, const std::string& key) {
  std::istringstream names(keys);
  int i = 0;
  for (std::string name; names >> name; ++i)
    if (name == key) return i;
  return -1;
}

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s == " " ? "space" : s;
}

const KeyBinding* Lookup(const std::string& key, int mods, int* index) {
  for (const KeyBinding& b : kBindings) {
    if (b.mods != mods) continue;
    if (const int at = PlaceIn(b.keys, key); at >= 0) {
      if (index) *index = at;
      return &b;
    }
  }
  return nullptr;
}

}  // namespace

std::span<const KeyBinding> Keymap() {
  return kBindings;
}

const KeyBinding* FindKey(const std::string& key, bool ctrl, bool shift, int* index) {
  const std::string name = Lower(key);
  const int mods = (ctrl ? kCtrl : 0) | (shift ? kShift : 0);
  if (const KeyBinding* b = Lookup(name, mods, index)) return b;
  return shift ? Lookup(name, mods & ~kShift, index) : nullptr;
}

std::string KeyLabel(const KeyBinding& b) {
  if (b.label[0] != '\0') return b.label;
  std::istringstream names(b.keys);
  std::string label;
  for (std::string name; names >> name;) {
    if (name == "f1" || name == "f5" || name == "f9" || name == "f12") name[0] = 'F';
    std::string mods =
        (b.mods & kCtrl ? "ctrl+" : "") + std::string(b.mods & kShift ? "shift+" : "");
    label += (label.empty() ? "" : " or ") + mods + name;
  }
  return label;
}

std::string KeymapMarkdown() {
  std::string md = "| keys | |\n|---|---|\n";
  for (const KeyBinding& b : kBindings) {
    if (b.words[0] == '\0') continue;
    std::string label = KeyLabel(b);
    // A | in a key would end the cell.
    std::replace(label.begin(), label.end(), '|', '/');
    md += "| " + label + " | " + b.words + " |\n";
  }
  return md;
}

}  // namespace sandfall::game
