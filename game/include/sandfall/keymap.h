// The keymap: one table of what every key and mouse gesture does, read by the window, the page
// (through the C API), their help and the README.
#pragma once

#include <span>
#include <string>

namespace sandfall::game {

/// The modifiers a binding needs.
enum Mods { kNoMods = 0, kCtrl = 1, kShift = 2, kCtrlShift = 3 };

struct KeyBinding {
  /// The keys, by name, any of which does it: a printable key as the character it types
  /// unshifted ("a", "[", "/"), or "space", "tab", "escape", "f1".."f12"; "" for a gesture of
  /// the mouse, which the front ends handle themselves.
  const char* keys;
  Mods mods;
  /// What it does, by name ("undo", "brush", "zoom-in", ...; "" for a gesture).
  const char* action;
  /// The help's words for it; a binding with none is left out of the help (another names it).
  const char* words;
  /// How the help writes the keys, when it is not the keys themselves ("1 .. 9", "left drag").
  const char* label = "";
};

/// Every binding, in the order the help lists them.
std::span<const KeyBinding> Keymap();
/// The binding of a key with these modifiers (a shifted key no binding names with shift is
/// looked up without it: shift+= is still +), or nullptr; `index` (if given) is the key's place
/// among the binding's keys (for "slot": 0 for 1, ... 8 for 9).
const KeyBinding* FindKey(const std::string& key, bool ctrl, bool shift, int* index = nullptr);
/// How the help writes a binding's keys: its label, or its keys with their modifiers
/// ("ctrl+z", "+ or =").
std::string KeyLabel(const KeyBinding& b);
/// The help as a Markdown table (what the README prints).
std::string KeymapMarkdown();

}  // namespace sandfall::game
