// sandfall io: files in and out of the engine. Materials files (TOML), scene PNGs, PNG
// writing, and writes that never leave a half-written file behind.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "sandfall/engine.h"

namespace sandfall::io {

/// `text` with what a terminal would act on or hide spelled out: control characters as \n,
/// \r, \t, \0 or \xHH, bytes that are not UTF-8 as \xHH, and C1 controls and
/// bidirectional overrides as \uHHHH. For messages that quote input.
std::string Printable(std::string_view text);

/// What the player is told when a step left `pieces` of a body brush's stroke static
/// (StepStats::bodies_refused): why, and that they stay where they were painted. The window's
/// and the page's words.
std::string BodiesRefused(const World& world, int pieces);
/// What the player is told when a load gave up `bodies` bodies whose materials are no longer all
/// rigid (LoadOptions::bodies_dropped).
std::string BodiesDropped(int64_t bodies);

/// A problem with a file or its contents. The message is one line that names the file; what
/// it quotes of the input is made Printable.
class Error : public std::runtime_error {
 public:
  enum class Kind { kInput, kSystem };  ///< bad input (exit 2) or a failure of the system (1)
  Error(Kind kind, const std::string& message)
      : std::runtime_error(Printable(message)), kind(kind) {}
  Kind kind;
};

//-----------------------------------------------------------------------------
// Materials
//-----------------------------------------------------------------------------

/// The materials file built into the program (data/materials.toml).
std::string_view DefaultMaterialsText();
/// The built-in table, compiled once.
std::shared_ptr<const MaterialTable> DefaultMaterials();
/// Parses and compiles a materials file's text; errors read "NAME:LINE: key: what is wrong".
std::shared_ptr<const MaterialTable> ParseMaterials(std::string_view text, const std::string& name);
/// Reads, parses and compiles a materials file.
std::shared_ptr<const MaterialTable> LoadMaterials(const std::string& path);
/// The name of a kind as the materials file spells it: "powder".
std::string_view KindName(Kind kind);
/// "#rrggbb".
std::string ColorHex(uint32_t rgb);

//-----------------------------------------------------------------------------
// Images
//-----------------------------------------------------------------------------

inline constexpr int64_t kMaxImagePixels = int64_t{kMaxWorldSide} * kMaxWorldSide;
/// The largest PNG file read as a scene or picture.
inline constexpr size_t kMaxPngFileBytes = size_t{256} << 20;

/// 8-bit RGBA pixels, row by row from the top.
struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;
  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<size_t>(w) * h * 4, 0) {}
};

/// Reads a PNG of at most 8192x8192 pixels.
Image ReadPng(const std::string& path);
/// Decodes a PNG held in memory; `name` is used in messages.
Image DecodePng(std::span<const uint8_t> bytes, const std::string& name);
/// Encodes an image as PNG.
std::vector<uint8_t> EncodePng(const Image& image);
/// Writes an image as PNG, atomically.
void WritePng(const std::string& path, const Image& image);

//-----------------------------------------------------------------------------
// Files
//-----------------------------------------------------------------------------

/// Reads a whole file of at most `limit` bytes.
std::vector<uint8_t> ReadFile(const std::string& path, size_t limit);
/// Writes `bytes` to a temporary file beside `path`, flushes it to disk, and renames it over
/// `path`: a reader sees the old file or the new one, never a part. Stale temporaries of
/// sandfall's own in that folder (see docs/save-format.md) are removed first.
void WriteFileAtomic(const std::string& path, std::span<const uint8_t> bytes);
/// Makes each of `signals` (SIGINT, SIGTERM, SIGHUP) whose action is still the default remove
/// the temporary files being written before the process ends as the signal says. Signals a
/// program already handles or ignores are left alone.
void RemoveTemporariesOnSignals(std::initializer_list<int> signals);

//-----------------------------------------------------------------------------
// Scenes
//-----------------------------------------------------------------------------

/// Builds a world from an image in scene colours (each pixel the exact colour of a material;
/// black or fully transparent is empty). The world takes the image's size; `def` gives the
/// rest. `name` is used in messages.
World SceneFromImage(const Image& image, const WorldDef& def, const std::string& name);
/// What SceneFromImage's message says of a colour that is no material's.
inline constexpr std::string_view kNotASceneColour = "is no material's scene colour";
/// Reads a scene PNG into a new world.
World LoadScene(const std::string& path, const WorldDef& def);
/// The world in scene colours: loading it again gives the same materials in the same cells.
Image SceneImage(const World& world);

//-----------------------------------------------------------------------------
// Figures
//-----------------------------------------------------------------------------

/// Whether `text` is a whole number as sandfall reads one: decimal digits alone, with no sign,
/// 0x, exponent, space or separator (leading zeros mean nothing).
bool IsDecimal(std::string_view text);
/// Reads such a number of at most `max`; false if `text` is not one or is larger.
bool ParseDecimal(std::string_view text, uint64_t max, uint64_t& out);

/// "0123456789abcdef": a world hash as 16 hex digits.
std::string HashHex(uint64_t hash);
/// One line of JSON: width, height, steps, seed, hash, counts (material name -> cells).
std::string StatsJson(const World& world);

}  // namespace sandfall::io
