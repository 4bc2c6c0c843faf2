// .sand save files: a little-endian header with the material names, the cells compressed with
// zstd, and a checksum over everything before it. Loading checks every size against the file
// and the limits before it allocates, and every cell before it builds the world.
#include "sandfall/save.h"

#include <zstd.h>
#include <zstd_errors.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <unordered_map>

#include "packing.h"
#include "sandfall/creation.h"
#include "sandfall/io.h"

namespace sandfall::io {
namespace {

constexpr size_t kMaxSaveBytes = size_t{1} << 30;  // a full 8192x8192 world packs far smaller
constexpr int kMaxNames = 255;
constexpr uint64_t kMaxSavedCount = uint64_t{1} << 63;

/// A 64-bit checksum of the bytes (FNV-1a over 8-byte words, then mixed).
uint64_t Checksum(std::span<const uint8_t> bytes) {
  uint64_t h = 0xcbf29ce484222325ULL;
  size_t i = 0;
  for (; i + 8 <= bytes.size(); i += 8) {
    uint64_t w;
    std::memcpy(&w, bytes.data() + i, 8);
    h = (h ^ w) * 0x100000001b3ULL;
  }
  for (; i < bytes.size(); ++i) h = (h ^ bytes[i]) * 0x100000001b3ULL;
  h ^= h >> 31;
  h *= 0x7fb5d329728ea185ULL;
  return h ^ (h >> 27);
}

class Writer {
 public:
  void U8(uint8_t v) { out.push_back(v); }
  void U16(uint16_t v) { Le(v, 2); }
  void U32(uint32_t v) { Le(v, 4); }
  void U64(uint64_t v) { Le(v, 8); }
  void Bytes(const void* p, size_t n) {
    const uint8_t* b = static_cast<const uint8_t*>(p);
    out.insert(out.end(), b, b + n);
  }
  std::vector<uint8_t> out;

 private:
  void Le(uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
  }
};

class Reader {
 public:
  Reader(std::span<const uint8_t> b, const std::string& name) : b_(b), name_(name) {}
  [[noreturn]] void Fail(const std::string& what) const {
    throw Error(Error::Kind::kInput, name_ + ": " + what);
  }
  void Need(size_t n, const char* what) const {
    if (b_.size() - pos_ < n) Fail(std::string("truncated (the file ends inside ") + what + ")");
  }
  uint64_t Le(int n, const char* what) {
    Need(static_cast<size_t>(n), what);
    uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= uint64_t{b_[pos_ + static_cast<size_t>(i)]} << (8 * i);
    pos_ += static_cast<size_t>(n);
    return v;
  }
  std::span<const uint8_t> Take(size_t n, const char* what) {
    Need(n, what);
    std::span<const uint8_t> s = b_.subspan(pos_, n);
    pos_ += n;
    return s;
  }
  size_t pos() const { return pos_; }
  size_t left() const { return b_.size() - pos_; }

 private:
  std::span<const uint8_t> b_;
  const std::string& name_;
  size_t pos_ = 0;
};

}  // namespace

constexpr size_t kBodyHeaderBytes = 6 * 4 + 1 + 4;  // pose, velocities, awake, cell count
constexpr size_t kBodyCellBytes = 4 * 2;            // local x, y, grid x, y

uint64_t MaxBodiesBytes(uint64_t cells) {
  // Each cell of the world is in one body at most, and a body has at least one cell.
  return 4 + cells * (kBodyHeaderBytes + kBodyCellBytes);
}

uint32_t FloatBits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}
float BitsFloat(uint64_t u) {
  const uint32_t v = static_cast<uint32_t>(u);
  float f;
  std::memcpy(&f, &v, 4);
  return f;
}

std::vector<uint8_t> EncodeBodies(const World& world) {
  Writer w;
  const std::vector<BodyInfo> list = world.Bodies();
  w.U32(static_cast<uint32_t>(list.size()));
  for (const BodyInfo& b : list) {
    for (const float f : {b.x, b.y, b.angle, b.vx, b.vy, b.spin}) w.U32(FloatBits(f));
    w.U8(b.awake ? 1 : 0);
    w.U32(static_cast<uint32_t>(b.cells.size()));
    for (const BodyCell& c : b.cells) {
      w.U16(static_cast<uint16_t>(c.local_x)), w.U16(static_cast<uint16_t>(c.local_y));
      w.U16(static_cast<uint16_t>(c.x)), w.U16(static_cast<uint16_t>(c.y));
    }
  }
  return std::move(w.out);
}

std::vector<BodyInfo> DecodeBodies(std::span<const uint8_t> bytes, const std::string& name,
                                   uint64_t world_cells) {
  Reader r(bytes, name);
  const uint64_t n = r.Le(4, "the bodies");
  if (n > r.left() / kBodyHeaderBytes) r.Fail("the bodies section is cut short");
  if (n > world_cells)
    r.Fail("the bodies section holds " + std::to_string(n) + " bodies, more than the world's " +
           std::to_string(world_cells) + " cells");
  // Grown as the bodies are read, each checked as it comes: a section that claims more than
  // it holds fails before it is given room.
  std::vector<BodyInfo> list;
  uint64_t cells = 0;
  for (uint64_t k = 0; k < n; ++k) {
    BodyInfo& b = list.emplace_back();
    r.Need(kBodyHeaderBytes, "the bodies");
    for (float* f : {&b.x, &b.y, &b.angle, &b.vx, &b.vy, &b.spin})
      *f = BitsFloat(r.Le(4, "the bodies"));
    const uint64_t awake = r.Le(1, "the bodies");
    if (awake > 1) r.Fail("a body's awake flag is " + std::to_string(awake) + ", not 0 or 1");
    b.awake = awake == 1;
    const uint64_t count = r.Le(4, "the bodies");
    if (count == 0) r.Fail("body " + std::to_string(k) + " has no cells");
    cells += count;
    if (count > r.left() / kBodyCellBytes) r.Fail("the bodies section is cut short");
    if (cells > world_cells)
      r.Fail("the bodies hold more cells than the world's " + std::to_string(world_cells));
    b.cells.resize(static_cast<size_t>(count));
    for (BodyCell& c : b.cells) {
      c.local_x = static_cast<int32_t>(r.Le(2, "the bodies"));
      c.local_y = static_cast<int32_t>(r.Le(2, "the bodies"));
      c.x = static_cast<int32_t>(r.Le(2, "the bodies"));
      c.y = static_cast<int32_t>(r.Le(2, "the bodies"));
    }
  }
  if (r.left() != 0) r.Fail("the bodies section runs on past its bodies");
  return list;
}

uint64_t SaveChecksum(std::span<const uint8_t> bytes) {
  return Checksum(bytes);
}

bool IsSaveFile(const std::string& path) {
  return path.size() >= 5 && path.compare(path.size() - 5, 5, ".sand") == 0;
}

std::vector<uint8_t> EncodeWorld(const World& world) {
  const MaterialTable& table = world.Materials();
  const std::vector<LayerView> layers = world.Layers();
  size_t layers_size = 0;
  for (const LayerView& l : layers)
    layers_size += static_cast<size_t>(l.width) * l.height * static_cast<size_t>(l.element_bytes);
  const std::vector<uint8_t> bodies = EncodeBodies(world);

  Writer w;
  w.out.reserve(ZSTD_CStreamOutSize());  // the header, and the frame's first output
  w.Bytes(kSaveMagic, sizeof kSaveMagic);
  w.U32(kSaveVersion);
  w.U32(static_cast<uint32_t>(world.Width()));
  w.U32(static_cast<uint32_t>(world.Height()));
  w.U64(world.StepCount());
  w.U64(world.Seed());
  w.U64(world.Edits());
  w.U16(static_cast<uint16_t>(table.Size()));
  for (int id = 0; id < table.Size(); ++id) {
    const std::string& name = table.Def(id).name;
    w.U8(static_cast<uint8_t>(name.size()));
    w.Bytes(name.data(), name.size());
  }
  w.U16(static_cast<uint16_t>(layers.size()));
  for (const LayerView& l : layers) {
    w.U8(static_cast<uint8_t>(l.name.size()));
    w.Bytes(l.name.data(), l.name.size());
    w.U8(static_cast<uint8_t>(l.element_bytes));
    w.U8(static_cast<uint8_t>(l.scale));
  }
  w.U64(layers_size);
  w.U64(bodies.size());
  // The compressed size goes here once it is known; the frame is written in place after it.
  const size_t size_at = w.out.size();
  w.U64(0);
  const size_t header = w.out.size();
  // Each layer packed from the world as it is, a block at a time, so that saving takes little
  // more memory than the world and its file; with zstd's own checksum of the content at the end
  // of the frame, which loading checks: a payload damaged under a recomputed outer checksum is
  // refused, not loaded.
  detail::Packer packer(w.out, layers_size + bodies.size(), 3, true, [](const std::string&) {
    throw Error(Error::Kind::kSystem, "compressing the world failed");
  });
  for (const LayerView& l : layers) packer.PutPlanes(l);
  packer.Put(bodies.data(), bodies.size());
  packer.End();
  const size_t n = w.out.size() - header;
  for (int b = 0; b < 8; ++b)
    w.out[size_at + static_cast<size_t>(b)] = static_cast<uint8_t>(n >> (8 * b));
  w.U64(Checksum(w.out));
  return std::move(w.out);
}

void SaveWorld(const std::string& path, const World& world) {
  WriteFileAtomic(path, EncodeWorld(world));
}

namespace {

/// The bodies all of whose cells in `world` are of rigid materials; counts the others in
/// `dropped` (if given). A cell outside the world is left for World::RestoreBodies to refuse.
std::vector<BodyInfo> StillRigid(const World& world, std::vector<BodyInfo> bodies,
                                 int64_t* dropped) {
  auto rigid = [&](const BodyCell& c) {
    return !world.Inside(c.x, c.y) || world.Materials().Def(world.At(c.x, c.y).material).rigid;
  };
  const size_t before = bodies.size();
  std::erase_if(bodies, [&](const BodyInfo& b) {
    return !std::all_of(b.cells.begin(), b.cells.end(), rigid);
  });
  if (dropped != nullptr) *dropped = static_cast<int64_t>(before - bodies.size());
  return bodies;
}

/// The saved cells as the current table has them: materials found by name, the saved ids
/// becoming the table's. What a cell's other fields may hold depends on its material in the
/// current table; what it may not is cleared. Cells of materials the table lacks are emptied
/// and counted (the first one's name in `unknown`).
int64_t MapCells(const Reader& r, const std::vector<std::string>& names, const MaterialTable& table,
                 std::vector<Cell>& cells, std::string& unknown) {
  struct Saved {
    int id;         // in the current table, or -1
    bool source;    // its timer is a saved material id
    bool can_burn;  // the burning flag means something
    bool still;     // empty or static: no speed, no state
  };
  std::vector<Saved> saved(names.size());
  for (size_t i = 0; i < names.size(); ++i) {
    const int id = table.Find(names[i]);
    saved[i].id = id;
    if (id < 0) continue;
    const MaterialDef& d = table.Def(id);
    saved[i].source = d.behavior == "source";
    saved[i].can_burn = d.flammability > 0.0f;
    saved[i].still = d.kind == Kind::kEmpty || d.kind == Kind::kStatic;
  }
  if (saved[0].id != 0) r.Fail("the first saved material is not empty");
  int64_t dropped = 0;
  for (size_t i = 0; i < cells.size(); ++i) {
    Cell& c = cells[i];
    if (c.material >= names.size())
      r.Fail("cell " + std::to_string(i) + " holds material " + std::to_string(c.material) +
             ", but the save names only " + std::to_string(names.size()));
    const Saved& sm = saved[c.material];
    if (sm.id <= 0) {
      if (sm.id < 0) {
        if (unknown.empty()) unknown = names[c.material];
        ++dropped;
      }
      c = Cell{};  // empty, all zero
      continue;
    }
    c.material = static_cast<uint8_t>(sm.id);
    // A source keeps the material it pours in its timer: that is a saved id too.
    if (sm.source && c.timer != 0)
      c.timer = static_cast<uint8_t>(
          c.timer < names.size() && saved[c.timer].id > 0 ? saved[c.timer].id : 0);
    if (!sm.can_burn) c.state &= static_cast<uint8_t>(~Cell::kBurning);
    if (sm.still) c.SetSpeed(0);
  }
  return dropped;
}

/// A layer the payload holds, as its header lists it.
struct SavedLayer {
  std::string name;
  uint64_t element_bytes, scale, count;  // count: elements
};

/// What a save's header says, checked: the world's size and counters, its materials' names,
/// its layers, and where its payload is.
struct SaveHeader {
  uint64_t version = 0, width = 0, height = 0, step = 0, seed = 0, edits = 0;
  std::vector<std::string> names;
  std::vector<SavedLayer> layers;
  uint64_t layers_size = 0, bodies_size = 0;
  std::span<const uint8_t> packed;
};

/// The material names of a save, by saved id.
std::vector<std::string> ReadNames(Reader& r) {
  const uint64_t count = r.Le(2, "the material names");
  if (count < 1 || count > kMaxNames) r.Fail("bad number of materials " + std::to_string(count));
  std::vector<std::string> names;
  for (uint64_t i = 0; i < count; ++i) {
    const size_t len = r.Le(1, "the material names");
    std::span<const uint8_t> s = r.Take(len, "the material names");
    names.emplace_back(s.begin(), s.end());
    // Two ids of one name: which of them would a source's timer, or a cell, mean?
    if (std::find(names.begin(), names.end() - 1, names.back()) != names.end() - 1)
      r.Fail("material \"" + names.back() + "\" is named twice");
  }
  return names;
}

/// The layers the payload holds, in order, each checked against this sandfall's before anything
/// is allocated; the bytes they take, in `size`. Versions 1 to 3 name none: theirs were the
/// cells and (from 3) temperatures.
std::vector<SavedLayer> ReadLayers(Reader& r, const SaveHeader& h, const WorldDef& def,
                                   uint64_t& size) {
  const uint64_t cells_count = h.width * h.height;
  std::vector<SavedLayer> layers;
  size = 0;
  if (h.version < 4) {
    const uint64_t per_cell = r.Le(4, "the header");
    // Versions 1 and 2 had no temperatures.
    const uint64_t want_per_cell = h.version < 3 ? 4 : 8;
    if (per_cell != want_per_cell) r.Fail("bad cell size " + std::to_string(per_cell));
    layers.push_back({"cells", 4, 1, cells_count});
    if (h.version == 3) layers.push_back({"temperature", 4, 1, cells_count});
    size = cells_count * per_cell;
    return layers;
  }
  WorldDef shape = def;
  shape.width = static_cast<int>(h.width), shape.height = static_cast<int>(h.height);
  const std::vector<LayerInfo> known = WorldLayers(shape);
  const uint64_t n = r.Le(2, "the layers");
  for (uint64_t i = 0; i < n; ++i) {
    const size_t len = r.Le(1, "the layers");
    std::span<const uint8_t> s = r.Take(len, "the layers");
    SavedLayer l{std::string(s.begin(), s.end()), r.Le(1, "the layers"), r.Le(1, "the layers"), 0};
    auto it = std::find_if(known.begin(), known.end(),
                           [&](const LayerInfo& k) { return k.name == l.name; });
    if (it == known.end())
      r.Fail("layer \"" + l.name + "\" is not one this sandfall knows (saved by a newer one?)");
    if (l.element_bytes != static_cast<uint64_t>(it->element_bytes) ||
        l.scale != static_cast<uint64_t>(it->scale))
      r.Fail("layer \"" + l.name + "\" has " + std::to_string(l.element_bytes) +
             "-byte elements of " + std::to_string(l.scale) + " cells, not " +
             std::to_string(it->element_bytes) + " of " + std::to_string(it->scale));
    for (const SavedLayer& other : layers)
      if (other.name == l.name) r.Fail("layer \"" + l.name + "\" is saved twice");
    l.count = ((h.width + l.scale - 1) / l.scale) * ((h.height + l.scale - 1) / l.scale);
    size += l.count * l.element_bytes;
    layers.push_back(std::move(l));
  }
  if (layers.empty() || layers[0].name != "cells") r.Fail("the first layer is not the cells");
  return layers;
}

/// The payload's sizes, checked against the layers and the file, and its checksum.
void ReadPayload(Reader& r, std::span<const uint8_t> bytes, uint64_t want_size, SaveHeader& h) {
  h.layers_size = r.Le(8, "the header");
  // From version 6, the rigid bodies follow the layers in the payload: their count at least.
  h.bodies_size = h.version < 6 ? 0 : r.Le(8, "the header");
  if (h.version >= 6 && h.bodies_size < 4)
    r.Fail("the bodies section has " + std::to_string(h.bodies_size) +
           " bytes: it holds its count of bodies (4 bytes) at least");
  const uint64_t packed_size = r.Le(8, "the header");
  const std::string world = std::to_string(h.width) + "x" + std::to_string(h.height) + " world";
  if (h.layers_size != want_size)
    r.Fail("the payload holds " + std::to_string(h.layers_size) + " bytes, not the " +
           std::to_string(want_size) + " a " + world + " needs");
  if (h.bodies_size > MaxBodiesBytes(h.width * h.height))
    r.Fail("the bodies section's " + std::to_string(h.bodies_size) + " bytes are more than the " +
           "bodies of a " + world + " can take (" +
           std::to_string(MaxBodiesBytes(h.width * h.height)) + ")");
  const uint64_t raw_size = h.layers_size + h.bodies_size;
  if (r.left() < 8 || packed_size > r.left() - 8) r.Fail("truncated (the payload is cut short)");
  if (packed_size != r.left() - 8) r.Fail("the payload's size does not match the file");
  if (packed_size > ZSTD_compressBound(raw_size)) r.Fail("the payload is larger than it can be");
  const size_t body = r.pos() + static_cast<size_t>(packed_size);
  h.packed = r.Take(static_cast<size_t>(packed_size), "the payload");
  const uint64_t stored = r.Le(8, "the checksum");
  if (stored != Checksum(bytes.first(body))) r.Fail("checksum mismatch: the file is damaged");
  // The frame says what it holds: check it before unpacking it.
  const unsigned long long content = ZSTD_getFrameContentSize(h.packed.data(), h.packed.size());
  if (content != raw_size) r.Fail("the payload does not hold the world's cells");
}

SaveHeader ReadHeader(Reader& r, std::span<const uint8_t> bytes, const WorldDef& def) {
  SaveHeader h;
  if (bytes.size() < sizeof kSaveMagic ||
      std::memcmp(bytes.data(), kSaveMagic, sizeof kSaveMagic) != 0)
    r.Fail("not a sandfall save (wrong magic)");
  r.Take(sizeof kSaveMagic, "the magic");
  h.version = r.Le(4, "the version");
  if (h.version < 1 || h.version > kSaveVersion)
    r.Fail("unknown save version " + std::to_string(h.version) + " (this sandfall reads 1 to " +
           std::to_string(kSaveVersion) + ")");
  h.width = r.Le(4, "the header"), h.height = r.Le(4, "the header");
  if (h.width < 1 || h.height < 1 || h.width > kMaxWorldSide || h.height > kMaxWorldSide)
    r.Fail("world size " + std::to_string(h.width) + "x" + std::to_string(h.height) +
           " is outside 1x1 .. 8192x8192");
  h.step = r.Le(8, "the header"), h.seed = r.Le(8, "the header");
  h.edits = r.Le(8, "the header");
  // Counters that could wrap on the next step or edit: no world gets there (2^63 steps are
  // 4.8 billion years at 60 a second), so they are damage.
  if (h.step > kMaxSavedCount)
    r.Fail("step count " + std::to_string(h.step) + " is beyond 2^63: the file is damaged");
  if (h.edits > kMaxSavedCount)
    r.Fail("edit count " + std::to_string(h.edits) + " is beyond 2^63: the file is damaged");
  h.names = ReadNames(r);
  uint64_t want_size = 0;
  h.layers = ReadLayers(r, h, def, want_size);
  ReadPayload(r, bytes, want_size, h);
  return h;
}

/// The world's cells from the payload's first layer, mapped to `def`'s materials by name.
std::vector<Cell> UnpackCells(Reader& r, const SaveHeader& h, detail::Unpacker& unpacker,
                              const WorldDef& def, const LoadOptions& options) {
  const size_t cell_count = static_cast<size_t>(h.width * h.height);
  std::vector<Cell> cells(cell_count);
  static_assert(sizeof(Cell) == 4, "a cell's four bytes, in order, as the save keeps them");
  // Version 1 kept each cell's four bytes together; later versions keep four byte planes.
  if (h.version == 1)
    unpacker.Read(cells.data(), cell_count * sizeof(Cell));
  else
    unpacker.ReadPlanes(reinterpret_cast<uint8_t*>(cells.data()), cell_count, sizeof(Cell));
  std::string unknown;
  const int64_t dropped = MapCells(r, h.names, *def.materials, cells, unknown);
  if (dropped > 0 && !options.drop_unknown)
    r.Fail(std::to_string(dropped) + " cells are of material \"" + unknown +
           "\", which the materials lack (--drop-unknown empties them)");
  if (options.dropped) *options.dropped = dropped;
  return cells;
}

/// The layers after the cells, in the order saved, each checked by the engine; one the save
/// lacks is as in a new world under these cells (before version 3, every temperature its
/// material's own).
void UnpackLayers(Reader& r, const SaveHeader& h, detail::Unpacker& unpacker, World& world) {
  for (const SavedLayer& l : std::span(h.layers).subspan(1)) {
    std::vector<uint8_t> elements(static_cast<size_t>(l.count * l.element_bytes));
    if (h.version < 4)
      unpacker.Read(elements.data(), elements.size());
    else
      unpacker.ReadPlanes(elements.data(), static_cast<size_t>(l.count),
                          static_cast<size_t>(l.element_bytes));
    try {
      world.RestoreLayer(l.name, elements);
    } catch (const std::invalid_argument& e) {
      r.Fail(e.what());
    }
  }
  for (const LayerView& have : world.Layers())
    if (std::none_of(h.layers.begin(), h.layers.end(),
                     [&](const SavedLayer& l) { return l.name == have.name; }))
      world.ResetLayer(have.name);
}

}  // namespace

World DecodeWorld(std::span<const uint8_t> bytes, const std::string& name, WorldDef def,
                  const LoadOptions& options) {
  Reader r(bytes, name);
  const SaveHeader h = ReadHeader(r, bytes, def);
  // The payload is unpacked a layer at a time into the world, so that loading takes little more
  // memory than the world.
  detail::Unpacker unpacker(h.packed, [&](const std::string& what) { r.Fail(what); });
  std::vector<Cell> cells = UnpackCells(r, h, unpacker, def, options);
  def.width = static_cast<int>(h.width);
  def.height = static_cast<int>(h.height);
  def.seed = h.seed;
  World world(def);
  world.Restore(cells, h.step, h.edits);
  std::vector<Cell>().swap(cells);  // its memory given back before the next layer's is taken
  UnpackLayers(r, h, unpacker, world);
  std::vector<uint8_t> section(static_cast<size_t>(h.bodies_size));
  unpacker.Read(section.data(), section.size());
  unpacker.End();
  const std::vector<BodyInfo> bodies =
      h.version < 6 ? std::vector<BodyInfo>{} : DecodeBodies(section, name, h.width * h.height);
  try {
    // Without bodies the world keeps every body's cells as static cells.
    world.RestoreBodies(def.bodies ? StillRigid(world, bodies, options.bodies_dropped) : bodies);
  } catch (const std::invalid_argument& e) {
    r.Fail(e.what());
  }
  return world;
}

World WithMaterials(const World& world, const WorldDef& def, int64_t* dropped,
                    int64_t* bodies_dropped) {
  // A save and a load, without the file: the load already maps materials by name and checks
  // every cell against the table it is given.
  LoadOptions o;
  o.drop_unknown = true;
  o.dropped = dropped;
  o.bodies_dropped = bodies_dropped;
  return DecodeWorld(EncodeWorld(world), "the world", def, o);
}

World LoadWorld(const std::string& path, const WorldDef& def, const LoadOptions& options) {
  WorldDef d = def;
  if (!d.materials) d.materials = DefaultMaterials();
  return DecodeWorld(ReadFile(path, kMaxSaveBytes), path, d, options);
}

World LoadAny(const std::string& path, const WorldDef& def, const LoadOptions& options) {
  if (IsSaveFile(path)) return LoadWorld(path, def, options);
  return WorldFromPng(ReadFile(path, kMaxCreationFileBytes), path, def, options);
}

}  // namespace sandfall::io
