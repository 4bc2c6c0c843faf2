// Creations: the world's save in a private chunk of a PNG of its picture. The chunks are read
// and written here byte by byte, not through libpng, so that the web build (which has no PNG
// codec) opens and makes creations with the same code.
#include "sandfall/creation.h"

#include <array>
#include <cstring>
#include <utility>

#include "png_chunks.h"
#include "sandfall/io.h"

namespace sandfall::io {
namespace {

using png_chunks::Be32;
using png_chunks::Chunk;
using png_chunks::EachChunk;
using png_chunks::kMaxChunkData;
using png_chunks::kSignature;

// A tEXt chunk that says what the file is, so that a picture whose world chunk a tool dropped
// (keeping its text) can say so.
constexpr std::string_view kSoftwareKey = "Software";
constexpr std::string_view kSoftwareValue = "sandfall creation";
// The chunk's fixed fields: its layout version, the save's version, the title's and the
// materials' lengths.
constexpr size_t kFixedFields = 4 + 4 + 2 + 4;

uint32_t Le(std::span<const uint8_t> b, size_t at, int n) {
  uint32_t v = 0;
  for (int i = 0; i < n; ++i) v |= uint32_t{b[at + static_cast<size_t>(i)]} << (8 * i);
  return v;
}

void PutLe(std::vector<uint8_t>& out, uint32_t v, int n) {
  for (int i = 0; i < n; ++i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
}

void PutChunk(std::vector<uint8_t>& out, std::string_view type, std::span<const uint8_t> data) {
  const auto length = static_cast<uint32_t>(data.size());
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<uint8_t>(length >> shift));
  const size_t typed = out.size();
  out.insert(out.end(), type.begin(), type.end());
  out.insert(out.end(), data.begin(), data.end());
  const uint32_t crc = PngCrc({out.data() + typed, out.size() - typed});
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<uint8_t>(crc >> shift));
}

std::vector<uint8_t> Text(std::string_view keyword, std::string_view text, bool international) {
  std::vector<uint8_t> data(keyword.begin(), keyword.end());
  data.push_back(0);
  // An iTXt (UTF-8) adds: not compressed, no compression method, no language, no translation.
  if (international) data.insert(data.end(), {0, 0, 0, 0});
  data.insert(data.end(), text.begin(), text.end());
  return data;
}

[[noreturn]] void Fail(const std::string& name, const std::string& what) {
  throw Error(Error::Kind::kInput, name + ": " + what);
}

/// A version this sandfall reads: 1 to `newest`.
void CheckVersion(const std::string& name, const char* what, uint32_t version, uint32_t newest) {
  if (version == 0) Fail(name, std::string("a creation of an unknown ") + what + " (0)");
  if (version > newest)
    Fail(name, std::string("a creation of ") + what + " " + std::to_string(version) +
                   ", newer than this sandfall reads (1 to " + std::to_string(newest) +
                   "): open it with a newer one");
}

CreationChunk ParseCreation(const Chunk& c, const std::string& name) {
  if (!c.whole) Fail(name, "the creation's world chunk is cut short (the file ends inside it)");
  const std::span<const uint8_t> crced(c.data.data() - 4, c.data.size() + 4);
  if (PngCrc(crced) != c.crc)
    Fail(name, "the creation's world chunk is damaged (its CRC does not match)");
  const std::span<const uint8_t> d = c.data;
  if (d.size() < kFixedFields) Fail(name, "the creation's world chunk is too short for its fields");
  CheckVersion(name, "layout", Le(d, 0, 4), kCreationVersion);
  CreationChunk out;
  out.save_version = Le(d, 4, 4);
  CheckVersion(name, "save version", out.save_version, kSaveVersion);
  const size_t title = Le(d, 8, 2);
  if (title > kMaxTitleBytes)
    Fail(name, "the creation's title is " + std::to_string(title) + " bytes, at most " +
                   std::to_string(kMaxTitleBytes));
  if (d.size() - 10 - 4 < title) Fail(name, "the creation's title runs past its chunk");
  out.info.title.assign(reinterpret_cast<const char*>(&d[10]), title);
  const size_t materials = Le(d, 10 + title, 4);
  if (materials > kMaxCreationMaterialsBytes)
    Fail(name, "the creation's materials are " + std::to_string(materials) + " bytes, at most " +
                   std::to_string(kMaxCreationMaterialsBytes));
  const size_t at = kFixedFields + title;
  if (d.size() - at < materials) Fail(name, "the creation's materials run past its chunk");
  out.info.materials_text.assign(reinterpret_cast<const char*>(&d[at]), materials);
  out.save = d.subspan(at + materials);
  if (out.save.size() < 12 || Le(out.save, 8, 4) != out.save_version)
    Fail(name, "the creation's world chunk holds no save of the version it gives");
  return out;
}

World CreationWorld(const CreationChunk& c, const std::string& name, WorldDef def,
                    const LoadOptions& options) {
  const bool own = options.creation_materials && !c.info.materials_text.empty();
  if (own) def.materials = ParseMaterials(c.info.materials_text, name + " (its materials)");
  if (!def.materials) def.materials = DefaultMaterials();
  World world = DecodeWorld(c.save, name, std::move(def), options);
  if (options.creation) {
    options.creation->title = c.info.title;
    if (own) options.creation->materials_text = c.info.materials_text;
  }
  return world;
}

}  // namespace

uint32_t PngCrc(std::span<const uint8_t> bytes, uint32_t crc) {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t n = 0; n < 256; ++n) {
      uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  crc = ~crc;
  for (uint8_t b : bytes) crc = table[(crc ^ b) & 0xff] ^ (crc >> 8);
  return ~crc;
}

bool IsPng(std::span<const uint8_t> bytes) {
  return bytes.size() >= sizeof kSignature &&
         std::memcmp(bytes.data(), kSignature, sizeof kSignature) == 0;
}

std::vector<uint8_t> EncodeCreation(std::span<const uint8_t> picture, const World& world,
                                    const CreationInfo& info) {
  if (!IsPng(picture) || picture.size() < 8 + 25 || Be32(&picture[8]) != 13 ||
      std::memcmp(&picture[12], "IHDR", 4) != 0)
    throw Error(Error::Kind::kInput, "a creation's picture must be a PNG");
  if (info.title.size() > kMaxTitleBytes)
    throw Error(Error::Kind::kInput,
                "a creation's title is at most " + std::to_string(kMaxTitleBytes) + " bytes");
  if (info.materials_text.size() > kMaxCreationMaterialsBytes)
    throw Error(Error::Kind::kInput, "a creation's materials file is at most 1 MiB");
  const std::vector<uint8_t> save = EncodeWorld(world);
  std::vector<uint8_t> data;
  PutLe(data, kCreationVersion, 4);
  PutLe(data, kSaveVersion, 4);
  PutLe(data, static_cast<uint32_t>(info.title.size()), 2);
  data.insert(data.end(), info.title.begin(), info.title.end());
  PutLe(data, static_cast<uint32_t>(info.materials_text.size()), 4);
  data.insert(data.end(), info.materials_text.begin(), info.materials_text.end());
  data.insert(data.end(), save.begin(), save.end());
  if (data.size() > kMaxChunkData)
    throw Error(Error::Kind::kInput, "the world is too large for a creation (its save is " +
                                         std::to_string(save.size()) + " bytes)");
  // After the signature and IHDR: what the file is, its title, its world, then the picture.
  constexpr size_t kHeader = 8 + 25;
  std::vector<uint8_t> out(picture.begin(), picture.begin() + kHeader);
  out.reserve(picture.size() + data.size() + 256);
  PutChunk(out, "tEXt", Text(kSoftwareKey, kSoftwareValue, false));
  if (!info.title.empty()) PutChunk(out, "iTXt", Text("Title", info.title, true));
  PutChunk(out, kCreationChunk, data);
  out.insert(out.end(), picture.begin() + kHeader, picture.end());
  return out;
}

std::optional<CreationChunk> FindCreation(std::span<const uint8_t> bytes, const std::string& name) {
  if (!IsPng(bytes)) return std::nullopt;
  std::optional<CreationChunk> found;
  bool marked = false;
  EachChunk(bytes, [&](const Chunk& c) {
    if (c.type == kCreationChunk) {
      found = ParseCreation(c, name);
      return false;
    }
    if (c.whole && c.type == "tEXt" &&
        c.data.size() == kSoftwareKey.size() + 1 + kSoftwareValue.size())
      marked |= std::memcmp(c.data.data() + kSoftwareKey.size() + 1, kSoftwareValue.data(),
                            kSoftwareValue.size()) == 0;
    return true;
  });
  if (!found && marked)
    Fail(name,
         "a sandfall creation whose world was stripped from it (a tool or host that "
         "re-encoded the picture dropped its sfWd chunk): open the original file");
  return found;
}

World DecodeCreation(std::span<const uint8_t> bytes, const std::string& name, WorldDef def,
                     const LoadOptions& options) {
  const std::optional<CreationChunk> c = FindCreation(bytes, name);
  if (!c)
    Fail(name,
         "a picture with no sandfall world in it (a creation keeps its world in an sfWd "
         "chunk, which a host that re-encodes pictures drops)");
  return CreationWorld(*c, name, std::move(def), options);
}

World WorldFromPng(std::span<const uint8_t> bytes, const std::string& name, const WorldDef& def,
                   const LoadOptions& options) {
  if (const std::optional<CreationChunk> c = FindCreation(bytes, name))
    return CreationWorld(*c, name, def, options);
  if (bytes.size() > kMaxPngFileBytes)
    Fail(name, "file is too large (" + std::to_string(bytes.size()) + " bytes, at most " +
                   std::to_string(kMaxPngFileBytes) + " for a scene)");
  const Image image = DecodePng(bytes, name);
  try {
    return SceneFromImage(image, def, name);
  } catch (const Error& e) {
    // A creation re-encoded whole has lost every sign of being one, and its shaded colours are
    // no scene's: say that it may be one.
    if (std::string_view(e.what()).find(kNotASceneColour) == std::string_view::npos) throw;
    throw Error(e.kind, std::string(e.what()) +
                            "; if it is a shared creation, it was re-encoded and its world "
                            "stripped: open the original file");
  }
}

}  // namespace sandfall::io
