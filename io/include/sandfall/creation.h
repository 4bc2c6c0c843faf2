// Creations: a PNG that any viewer shows as the world drawn, with the world's whole save, its
// title and (if it has its own) its materials file inside, in a private chunk. The layout is in
// docs/save-format.md.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sandfall/save.h"

namespace sandfall::io {

/// The chunk's type: ancillary (s), private (f), reserved bit clear (W), safe to copy (d).
inline constexpr char kCreationChunk[5] = "sfWd";
/// The layout of the chunk's own fields (the save inside has a version of its own).
inline constexpr uint32_t kCreationVersion = 1;
/// The longest title, bytes of UTF-8.
inline constexpr size_t kMaxTitleBytes = 200;
/// The largest materials file a creation carries (as --materials reads one).
inline constexpr size_t kMaxCreationMaterialsBytes = size_t{1} << 20;
/// The largest creation file read: a save's bound and a picture's.
inline constexpr size_t kMaxCreationFileBytes = (size_t{1} << 30) + (size_t{256} << 20);

/// What a creation says besides its world.
struct CreationInfo {
  std::string title;           ///< shown by viewers (an iTXt "Title") and by sandfall
  std::string materials_text;  ///< the materials file it was made under; "" for the built-in one
};

/// A creation's fields, pointing into the file's bytes.
struct CreationChunk {
  CreationInfo info;
  uint32_t save_version = 0;
  std::span<const uint8_t> save;  ///< a .sand file's bytes
};

/// `picture` (a PNG: the world as drawn) with `world`'s save and `info` put in after its header:
/// the same world, picture and info always give the same bytes. Throws io::Error (kInput) if
/// `picture` is not a whole PNG or the title or materials are too long.
std::vector<uint8_t> EncodeCreation(std::span<const uint8_t> picture, const World& world,
                                    const CreationInfo& info);

/// Whether `bytes` begin as a PNG does.
bool IsPng(std::span<const uint8_t> bytes);

/// The creation chunk of a PNG, checked (its CRC, its lengths, its versions), or nothing if the
/// PNG has none. Throws io::Error (kInput) naming `name` for a chunk that is damaged, cut short
/// or of a newer version, and for a picture that says it is a creation but lost its chunk.
std::optional<CreationChunk> FindCreation(std::span<const uint8_t> bytes, const std::string& name);

/// The world of a creation, under the materials it carries if it carries some and
/// `options.creation_materials`, else under `def.materials` (matched by name, as a save's).
/// Throws io::Error (kInput) naming `name` if it has no creation chunk or any part of it is bad
/// (the save inside is checked as LoadWorld checks one).
World DecodeCreation(std::span<const uint8_t> bytes, const std::string& name, WorldDef def,
                     const LoadOptions& options = {});

/// A PNG's world: its creation's if it has one, else the scene its colours map to.
World WorldFromPng(std::span<const uint8_t> bytes, const std::string& name, const WorldDef& def,
                   const LoadOptions& options = {});

/// The CRC-32 the PNG format puts after each chunk (of its type and data).
uint32_t PngCrc(std::span<const uint8_t> bytes, uint32_t crc = 0);

}  // namespace sandfall::io
