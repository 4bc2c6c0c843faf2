// The materials file: TOML in, MaterialTable out. This file checks the shape (known keys,
// types) and keeps every key's line; the engine checks the meaning, and its errors are
// mapped back to the line that caused them.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <set>

#include <toml++/toml.h>

#include "sandfall/io.h"
#include "sandfall/material_keys.h"

namespace sandfall::io {

extern const char kDefaultMaterialsToml[];

namespace {

constexpr size_t kMaxMaterialsFileBytes = 4 << 20;
constexpr int kMaxNesting = 32;  // the materials file needs 2: [[material]], a key's [min, max]

// toml++ 3.3 (Debian 12) reaches __builtin_unreachable() when it asks whether some characters
// beyond ASCII are whitespace, which it does outside strings and also while it reads on past a
// malformed value (found by fuzz/fuzz_materials). So toml++ is never shown such a character:
// in comments they become '?', in "basic strings" \u escapes (which toml++ turns back into the
// same UTF-8), and anywhere else, including 'literal strings' that have no escapes, they are
// refused here. Lines stay where they were, so errors still name the right one.
std::string ToAscii(std::string_view text, const std::string& file) {
  std::string out;
  out.reserve(text.size());
  size_t i = text.starts_with("\xEF\xBB\xBF") ? 3 : 0;  // a byte order mark
  int line = 1;
  auto fail = [&](const std::string& what) {
    throw Error(Error::Kind::kInput, file + ":" + std::to_string(line) + ": " + what);
  };
  auto at = [&](std::string_view s) { return text.substr(i, s.size()) == s; };
  auto high = [&](size_t k) { return static_cast<unsigned char>(text[k]) >= 0x80; };
  // The UTF-8 sequence at i, as a \u or \U escape.
  auto escape = [&] {
    const auto b = [&](size_t k) { return static_cast<unsigned char>(text[i + k]); };
    const unsigned char lead = b(0);
    const int n = lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC2 ? 2 : 0;
    if (n == 0 || lead >= 0xF5 || i + static_cast<size_t>(n) > text.size()) fail("invalid UTF-8");
    uint32_t cp = lead & (0x7Fu >> n);
    for (int k = 1; k < n; ++k) {
      if ((b(static_cast<size_t>(k)) & 0xC0) != 0x80) fail("invalid UTF-8");
      cp = (cp << 6) | (b(static_cast<size_t>(k)) & 0x3Fu);
    }
    if ((n == 3 && cp < 0x800) || (n == 4 && (cp < 0x10000 || cp > 0x10FFFF)) ||
        (cp >= 0xD800 && cp <= 0xDFFF))
      fail("invalid UTF-8");
    char buf[16];
    std::snprintf(buf, sizeof buf, cp > 0xFFFF ? "\\U%08X" : "\\u%04X", cp);
    out += buf;
    i += static_cast<size_t>(n);
  };
  auto copy = [&] {
    if (text[i] == '\n') ++line;
    out += text[i++];
  };
  // toml++ 3.3 recurses once for each part of a dotted key (`a.b.c = 1`, `[[a.b.c]]`), with no
  // limit: 40,000 parts overflow the stack. So nesting is counted here, where it is cheap: the
  // tables and arrays open around a key and the dots in it (which go on across quoted parts and
  // spaces, and end at anything else).
  int open = 0, dots = 0;
  auto nest = [&](char ch) {
    const bool key = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                     (ch >= '0' && ch <= '9') || ch == '_' || ch == '-' || ch == ' ' || ch == '\t';
    if (ch == '.') {
      ++dots;
    } else if (!key) {
      dots = 0;
      if (ch == '[' || ch == '{') ++open;
      if ((ch == ']' || ch == '}') && open > 0) --open;
    }
    if (open + dots > kMaxNesting)
      fail("keys, tables and arrays nest more than " + std::to_string(kMaxNesting) + " deep");
  };
  while (i < text.size()) {
    const char c = text[i];
    if (c == '#') {
      for (; i < text.size() && text[i] != '\n'; ++i) out += high(i) ? '?' : text[i];
    } else if (c == '"' || c == '\'') {
      const bool multi = at(std::string(3, c));
      const std::string close(multi ? 3 : 1, c);
      for (size_t k = 0; k < close.size(); ++k) copy();
      while (i < text.size() && !at(close) && (multi || text[i] != '\n')) {
        if (high(i)) {
          if (c == '\'')
            fail("a character beyond ASCII in a 'literal string' (write it in a \"string\")");
          escape();
        } else if (c == '"' && text[i] == '\\' && i + 1 < text.size() && !high(i + 1) &&
                   text[i + 1] != '\n') {
          copy();
          copy();
        } else {
          copy();
        }
      }
      if (at(close))
        for (size_t k = 0; k < close.size(); ++k) copy();
      // A multi-line string may end with one or two quotes of its own before the three.
      for (int extra = 0; multi && extra < 2 && i < text.size() && text[i] == c; ++extra) copy();
    } else if (high(i)) {
      fail("a character beyond ASCII outside a string or comment");
    } else {
      nest(c);
      copy();
    }
  }
  return out;
}

const std::set<std::string_view> kReactionKeys = {"a",
                                                  "b",
                                                  "a_into",
                                                  "b_into",
                                                  "chance",
                                                  "b_into_chance",
                                                  "min_temperature",
                                                  "max_temperature",
                                                  "at_rest"};

/// Where each entry and each of its keys sits in the file.
struct Lines {
  std::vector<int> entry;
  std::vector<std::map<std::string, int>> keys;
  int Of(int index, const std::string& key) const {
    if (index < 0 || index >= static_cast<int>(entry.size())) return 1;
    auto it = keys[static_cast<size_t>(index)].find(key);
    return it != keys[static_cast<size_t>(index)].end() ? it->second
                                                        : entry[static_cast<size_t>(index)];
  }
};

class Reader {
 public:
  Reader(const std::string& file, const toml::table& t, std::string what, int line)
      : file_(file), t_(t), what_(std::move(what)), line_(line) {}

  [[noreturn]] void Fail(int line, const std::string& message) const {
    throw Error(Error::Kind::kInput, file_ + ":" + std::to_string(line) + ": " + message);
  }
  [[noreturn]] void Fail(const toml::node& n, const std::string& key, const std::string& m) const {
    Fail(static_cast<int>(n.source().begin.line), what_ + ": " + key + ": " + m);
  }

  void CheckKeys(const std::set<std::string_view>& known) const {
    for (auto&& [k, v] : t_) {
      if (!known.count(k.str()))
        Fail(v, std::string(k.str()), "unknown key (known keys are listed in docs/materials.md)");
    }
  }
  void CheckKeys(std::span<const MaterialKey> known) const {
    for (auto&& [k, v] : t_) {
      const std::string_view name = k.str();  // (clang 14 captures no structured binding)
      if (std::none_of(known.begin(), known.end(),
                       [&](const MaterialKey& key) { return key.name == name; }))
        Fail(v, std::string(k.str()), "unknown key (known keys are listed in docs/materials.md)");
    }
  }

  const toml::node* Get(const char* key) const { return t_.get(key); }

  bool String(const char* key, std::string& out) const {
    const toml::node* n = Get(key);
    if (!n) return false;
    if (!n->is_string()) Fail(*n, key, "must be a string");
    out = n->as_string()->get();
    // Strings end up on a terminal (a description may run over lines), and a NUL would cut
    // short a message that quotes one.
    for (char c : out)
      if ((static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t') || c == 0x7f)
        Fail(*n, key, "\"" + out + "\" holds a control character");
    return true;
  }
  /// A number of key `k`; `range` says what it may be ("between 0 and 1"), for a message.
  void Number(const char* key, float& out, const std::string& range) const {
    const toml::node* n = Get(key);
    if (!n) return;
    if (!n->is_number()) Fail(*n, key, "must be a number");
    // A whole number a double cannot hold exactly is read as the nearest one, not as none.
    const double v = n->is_integer() ? static_cast<double>(n->as_integer()->get())
                                     : n->as_floating_point()->get();
    if (!std::isfinite(v)) Fail(*n, key, "must be a finite number, " + range);
    // At 1e9 and past it the engine reads "never" (kNoTemperature, kNoPressure): refused, as
    // every value past a key's range is.
    if (std::abs(v) >= 1e9) Fail(*n, key, std::string(key) + " must be " + range);
    out = static_cast<float>(v);
  }
  void Bool(const char* key, bool& out) const {
    const toml::node* n = Get(key);
    if (!n) return;
    if (!n->is_boolean()) Fail(*n, key, "must be true or false");
    out = n->as_boolean()->get();
  }
  void Int(const char* key, int& out) const {
    const toml::node* n = Get(key);
    if (!n) return;
    if (!n->is_integer()) Fail(*n, key, "must be a whole number");
    int64_t v = n->as_integer()->get();
    if (v < -1000000 || v > 1000000) Fail(*n, key, "out of range");
    out = static_cast<int>(v);
  }
  /// A whole number, or a pair [min, max] of them.
  void Range(const char* key, int& lo, int& hi) const {
    const toml::node* n = Get(key);
    if (!n) return;
    if (n->is_integer()) {
      Int(key, lo);
      hi = lo;
      return;
    }
    const toml::array* a = n->as_array();
    if (!a || a->size() != 2 || !(*a)[0].is_integer() || !(*a)[1].is_integer())
      Fail(*n, key, "must be a whole number or a pair [min, max]");
    int64_t v0 = (*a)[0].as_integer()->get(), v1 = (*a)[1].as_integer()->get();
    if (v0 < 0 || v1 > 1000000 || v0 > v1) Fail(*n, key, "must be 0 <= min <= max");
    lo = static_cast<int>(v0), hi = static_cast<int>(v1);
  }
  int KeyLine(const char* key) const {
    const toml::node* n = Get(key);
    return n ? static_cast<int>(n->source().begin.line) : line_;
  }

 private:
  const std::string& file_;
  const toml::table& t_;
  std::string what_;
  int line_;
};

uint32_t ParseColor(const Reader& r, const char* key) {
  std::string s;
  if (!r.String(key, s)) r.Fail(r.KeyLine(key), std::string("missing key ") + key);
  bool ok = s.size() == 7 && s[0] == '#';
  uint32_t v = 0;
  for (size_t i = 1; ok && i < s.size(); ++i) {
    char c = s[i];
    int d = c >= '0' && c <= '9'   ? c - '0'
            : c >= 'a' && c <= 'f' ? c - 'a' + 10
            : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                   : -1;
    if (d < 0) ok = false;
    v = v * 16 + static_cast<uint32_t>(std::max(d, 0));
  }
  if (!ok) r.Fail(*r.Get(key), key, "must be a colour \"#rrggbb\", not \"" + s + "\"");
  return v;
}

Kind ParseKind(const Reader& r) {
  std::string s;
  if (!r.String("kind", s)) r.Fail(r.KeyLine("kind"), "missing key kind");
  for (Kind k :
       {Kind::kEmpty, Kind::kStatic, Kind::kPowder, Kind::kLiquid, Kind::kGas, Kind::kFire})
    if (KindName(k) == s) return k;
  r.Fail(*r.Get("kind"), "kind",
         "unknown kind \"" + s + "\" (empty, static, powder, liquid, gas or fire)");
}

/// What a number key may be, as its errors say it: the engine's bounds (MaterialTable), or a
/// temperature's.
std::string RangeOf(const MaterialKey& k) {
  auto decimal = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return std::string(buf);
  };
  if (k.bounded) return "between " + decimal(k.lo) + " and " + decimal(k.hi) + std::string(k.unit);
  if (k.type == KeyType::kDegrees) return "between -273 and 9999 degrees C";
  return "less than 1e9 either way";
}

/// Reads key `k` of a [[material]] into `m`, as its type says.
void ReadKey(const Reader& r, const MaterialKey& k, MaterialDef& m, int line,
             const std::string& label) {
  const std::string key(k.name);
  switch (k.type) {
    case KeyType::kText:
    case KeyType::kMaterial:
    case KeyType::kBehavior:
      if (!r.String(key.c_str(), m.*k.text) && k.required)
        r.Fail(line, label + ": missing key " + key);
      break;
    case KeyType::kColor:
      m.*k.color = ParseColor(r, key.c_str());
      break;
    case KeyType::kKind:
      m.*k.kind = ParseKind(r);
      break;
    case KeyType::kNumber:
    case KeyType::kDegrees:
      r.Number(key.c_str(), m.*k.number, RangeOf(k));
      break;
    case KeyType::kWhole:
      r.Int(key.c_str(), m.*k.whole);
      break;
    case KeyType::kRange:
      r.Range(key.c_str(), m.*k.whole, m.*k.whole_max);
      break;
    case KeyType::kFlag:
      r.Bool(key.c_str(), m.*k.flag);
      break;
  }
}

void Record(Lines& lines, const toml::table& t, int line) {
  lines.entry.push_back(line);
  std::map<std::string, int> keys;
  for (auto&& [k, v] : t) keys[std::string(k.str())] = static_cast<int>(v.source().begin.line);
  lines.keys.push_back(std::move(keys));
}

const toml::array* EntryArray(const std::string& file, const toml::table& root, const char* key) {
  const toml::node* n = root.get(key);
  if (!n) return nullptr;
  if (!n->is_array_of_tables())
    throw Error(Error::Kind::kInput, file + ":" + std::to_string(n->source().begin.line) + ": " +
                                         key + ": must be written as [[" + key + "]] tables");
  return n->as_array();
}

}  // namespace

std::string_view KindName(Kind kind) {
  switch (kind) {
    case Kind::kEmpty:
      return "empty";
    case Kind::kStatic:
      return "static";
    case Kind::kPowder:
      return "powder";
    case Kind::kLiquid:
      return "liquid";
    case Kind::kGas:
      return "gas";
    case Kind::kFire:
      return "fire";
  }
  return "static";
}

std::string ColorHex(uint32_t rgb) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%06x", rgb & 0xFFFFFF);
  return buf;
}

std::shared_ptr<const MaterialTable> ParseMaterials(std::string_view text,
                                                    const std::string& file) {
  if (text.size() > kMaxMaterialsFileBytes)
    throw Error(Error::Kind::kInput, file + ": materials file is larger than 4 MiB");
  const std::string ascii = ToAscii(text, file);
  toml::table root;
  try {
    root = toml::parse(ascii, std::string_view(file));
  } catch (const toml::parse_error& e) {
    std::string what(e.description());
    throw Error(Error::Kind::kInput,
                file + ":" + std::to_string(e.source().begin.line) + ": " + what);
  }
  for (auto&& [k, v] : root) {
    if (k.str() != "material" && k.str() != "reaction")
      throw Error(Error::Kind::kInput, file + ":" + std::to_string(v.source().begin.line) +
                                           ": unknown key " + std::string(k.str()) +
                                           " (expected [[material]] and [[reaction]] tables)");
  }

  std::vector<MaterialDef> materials;
  std::vector<ReactionDef> reactions;
  Lines material_lines, reaction_lines;
  if (const toml::array* list = EntryArray(file, root, "material")) {
    for (const toml::node& node : *list) {
      const toml::table& t = *node.as_table();
      int line = static_cast<int>(t.source().begin.line);
      std::string label = "material " + std::to_string(materials.size() + 1);
      if (const toml::node* n = t.get("name"); n && n->is_string())
        label = "material \"" + n->as_string()->get() + "\"";
      Reader r(file, t, label, line);
      r.CheckKeys(MaterialKeys());
      MaterialDef m;
      for (const MaterialKey& k : MaterialKeys()) ReadKey(r, k, m, line, label);
      Record(material_lines, t, line);
      materials.push_back(std::move(m));
    }
  }
  if (const toml::array* list = EntryArray(file, root, "reaction")) {
    for (const toml::node& node : *list) {
      const toml::table& t = *node.as_table();
      int line = static_cast<int>(t.source().begin.line);
      Reader r(file, t, "reaction " + std::to_string(reactions.size() + 1), line);
      r.CheckKeys(kReactionKeys);
      ReactionDef d;
      if (!r.String("a", d.a)) r.Fail(line, "reaction: missing key a");
      if (!r.String("b", d.b)) r.Fail(line, "reaction: missing key b");
      r.String("a_into", d.a_into);
      r.String("b_into", d.b_into);
      r.Number("chance", d.chance, "between 0 and 1");
      r.Number("b_into_chance", d.b_into_chance, "between 0 and 1");
      r.Number("min_temperature", d.min_temperature, "between -273 and 9999 degrees C");
      r.Number("max_temperature", d.max_temperature, "between -273 and 9999 degrees C");
      r.Bool("at_rest", d.at_rest);
      Record(reaction_lines, t, line);
      reactions.push_back(std::move(d));
    }
  }
  if (materials.empty()) throw Error(Error::Kind::kInput, file + ": no [[material]] entries");

  try {
    return std::make_shared<const MaterialTable>(std::move(materials), std::move(reactions));
  } catch (const MaterialError& e) {
    const Lines& lines =
        e.where == MaterialError::Where::kReaction ? reaction_lines : material_lines;
    int line = lines.Of(e.index, e.key);
    std::string what = e.what();
    if (what.rfind(e.key + ": ", 0) != 0) what = e.key + ": " + what;  // no "key: key: ..."
    throw Error(Error::Kind::kInput, file + ":" + std::to_string(line) + ": " + what);
  }
}

std::shared_ptr<const MaterialTable> LoadMaterials(const std::string& path) {
  std::vector<uint8_t> bytes = ReadFile(path, kMaxMaterialsFileBytes);
  return ParseMaterials(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                        path);
}

std::string_view DefaultMaterialsText() {
  return kDefaultMaterialsToml;
}

std::shared_ptr<const MaterialTable> DefaultMaterials() {
  static std::shared_ptr<const MaterialTable> table;
  static std::once_flag once;
  std::call_once(once, [] { table = ParseMaterials(DefaultMaterialsText(), "materials.toml"); });
  return table;
}

}  // namespace sandfall::io
