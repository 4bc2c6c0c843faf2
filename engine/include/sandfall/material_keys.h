// The keys of a material, described once: the materials file's parsing, the engine's checks of
// ranges, `sandfall materials --json` and the key table of docs/materials.md all go over this
// list (as The Powder Toy's StructProperty list does for its elements).
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "sandfall/engine.h"

namespace sandfall {

/// What a key holds, and so how it is read and written.
enum class KeyType : uint8_t {
  kText,      ///< a string (description)
  kMaterial,  ///< the name of a material, "" for none (burns_into)
  kBehavior,  ///< the name of a behaviour in code, "" for none
  kColor,     ///< "#rrggbb"
  kKind,      ///< empty, static, powder, liquid, gas or fire
  kNumber,    ///< a finite number (density)
  kDegrees,   ///< degrees C; one at or past kNoTemperature is "never" (null in JSON)
  kWhole,     ///< a whole number (dispersion)
  kRange,     ///< a whole number or a pair [min, max] of them (burn_time)
  kFlag,      ///< true or false
};

/// One key of MaterialDef. The member pointer of its type is set; the others are null.
struct MaterialKey {
  std::string_view name;
  KeyType type;
  std::string MaterialDef::*text = nullptr;  ///< kText, kMaterial, kBehavior
  uint32_t MaterialDef::*color = nullptr;    ///< kColor
  Kind MaterialDef::*kind = nullptr;         ///< kKind
  float MaterialDef::*number = nullptr;      ///< kNumber, kDegrees
  int MaterialDef::*whole = nullptr;         ///< kWhole; kRange's min
  int MaterialDef::*whole_max = nullptr;     ///< kRange's max
  bool MaterialDef::*flag = nullptr;         ///< kFlag
  bool required = false;                     ///< a material must have it
  /// Bounds the engine checks (MaterialTable), when `bounded`: "<key> must be between <lo> and
  /// <hi><unit>" otherwise. Keys with a check of their own (density, burn_time) are not bounded.
  bool bounded = false;
  double lo = 0, hi = 0;
  std::string_view unit = {};  ///< " steps", " cells per step", or "" (a share)
  // The key's row of the table in docs/materials.md.
  std::string_view doc_type = {}, doc_default = {}, doc_meaning = {};
  /// Shown in the row of the key before it (hot_at, hot_latent, hot_into), with its type.
  bool doc_with_previous = false;
};

/// Every key of a [[material]], in the order the docs list them.
std::span<const MaterialKey> MaterialKeys();

/// The key table of docs/materials.md as the list gives it: a header and one line per row.
std::string MaterialKeysMarkdown();

}  // namespace sandfall
