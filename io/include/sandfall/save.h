// .sand save files: a whole world, exactly, so that a loaded world goes on as the saved one
// would have. The format is described in docs/save-format.md.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "sandfall/engine.h"

namespace sandfall::io {

inline constexpr char kSaveMagic[8] = {'S', 'A', 'N', 'D', 'F', 'A', 'L', 'L'};
inline constexpr uint32_t kSaveVersion = 6;

/// The bytes of a save of `world`: the same world always gives the same bytes.
std::vector<uint8_t> EncodeWorld(const World& world);
/// Saves `world` to `path` atomically (a temporary file, flushed, then renamed).
void SaveWorld(const std::string& path, const World& world);

struct CreationInfo;  // sandfall/creation.h

struct LoadOptions {
  /// Cells of materials the current table lacks become empty (and are counted in `dropped`)
  /// instead of failing the load.
  bool drop_unknown = false;
  int64_t* dropped = nullptr;
  /// Counts the bodies given up because a cell of theirs is no longer of a rigid material (the
  /// materials changed since the save: one was dropped, or is rigid no more): their cells stay
  /// as they are, static, or loose if their material now moves.
  int64_t* bodies_dropped = nullptr;
  /// A creation that carries its materials file opens under it rather than under the
  /// definition's materials (which a --materials given on the command line keeps).
  bool creation_materials = true;
  /// Receives a creation's title and materials file (its materials only if it opened under
  /// them), so that sharing the world again keeps them.
  CreationInfo* creation = nullptr;
};

/// Checks a save completely before building the world from it; `def` gives the materials and
/// threads (size, seed and step come from the save). Errors name `name` and the problem.
World DecodeWorld(std::span<const uint8_t> bytes, const std::string& name, WorldDef def,
                  const LoadOptions& options = {});
World LoadWorld(const std::string& path, const WorldDef& def, const LoadOptions& options = {});

/// The same world under another materials table, `def.materials` (a reloaded materials file),
/// and `def`'s threads: materials are matched by name, and the cells of materials the new
/// table lacks become empty air at their temperature; `dropped` (if given) counts them. Size,
/// seed, steps and every other cell go on exactly; `bodies_dropped` (if given) counts the bodies
/// given up as LoadOptions::bodies_dropped says.
World WithMaterials(const World& world, const WorldDef& def, int64_t* dropped = nullptr,
                    int64_t* bodies_dropped = nullptr);

/// The checksum a save ends with: of every byte before it.
uint64_t SaveChecksum(std::span<const uint8_t> bytes);

/// The rigid bodies of `world` as a save's bodies section holds them (docs/save-format.md).
std::vector<uint8_t> EncodeBodies(const World& world);
/// The bodies of a bodies section of a world of `world_cells` cells; throws io::Error (kInput)
/// naming `name` if it is cut short, runs on past its bodies, has a body of no cells or more
/// bodies or cells than the world has cells: each is checked as it is read, before room is made
/// for the next.
std::vector<BodyInfo> DecodeBodies(std::span<const uint8_t> bytes, const std::string& name,
                                   uint64_t world_cells);
/// The most bytes the bodies section of a world of `cells` cells can take.
uint64_t MaxBodiesBytes(uint64_t cells);

/// Whether a path names a save (ends in .sand) rather than a scene PNG or a creation.
bool IsSaveFile(const std::string& path);
/// A save, a creation or a scene PNG: a save by its name, a creation by its chunk.
World LoadAny(const std::string& path, const WorldDef& def, const LoadOptions& options = {});

}  // namespace sandfall::io
