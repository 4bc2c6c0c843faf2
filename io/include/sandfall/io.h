// sandfall io: files in and out of the engine. Materials files (TOML), scene PNGs, PNG
// writing, and writes that never leave a half-written file behind.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "sandfall/engine.h"

namespace sandfall::io {

/// A problem with a file or its contents. The message is one line that names the file.
class Error : public std::runtime_error {
 public:
  enum class Kind { kInput, kSystem };  ///< bad input (exit 2) or a failure of the system (1)
  Error(Kind kind, const std::string& message) : std::runtime_error(message), kind(kind) {}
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
/// `path`: a reader sees the old file or the new one, never a part.
void WriteFileAtomic(const std::string& path, std::span<const uint8_t> bytes);

//-----------------------------------------------------------------------------
// Scenes
//-----------------------------------------------------------------------------

/// Builds a world from an image in scene colours (each pixel the exact colour of a material;
/// black or fully transparent is empty). The world takes the image's size; `def` gives the
/// rest. `name` is used in messages.
World SceneFromImage(const Image& image, const WorldDef& def, const std::string& name);
/// Reads a scene PNG into a new world.
World LoadScene(const std::string& path, const WorldDef& def);
/// The world in scene colours: loading it again gives the same materials in the same cells.
Image SceneImage(const World& world);

//-----------------------------------------------------------------------------
// Figures
//-----------------------------------------------------------------------------

/// "0123456789abcdef": a world hash as 16 hex digits.
std::string HashHex(uint64_t hash);
/// One line of JSON: width, height, steps, seed, hash, counts (material name -> cells).
std::string StatsJson(const World& world);

}  // namespace sandfall::io
