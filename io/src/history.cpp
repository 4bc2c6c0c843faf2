// Undo history: zstd-compressed snapshots of the world within a bound of steps and bytes.
#include "sandfall/history.h"

#include <string>
#include <utility>

#include "packing.h"
#include "sandfall/io.h"
#include "sandfall/save.h"

namespace sandfall::io {

// A snapshot is compressed as it is read from the world, row by row, and kept in a buffer of
// its own size: no copy of the world and no buffer of zstd's worst case stay allocated, and
// the bound counts the bytes the snapshots really hold.

namespace {

[[noreturn]] void UndoFailed(const char* what) {
  throw Error(Error::Kind::kSystem, std::string("undo: ") + what);
}

}  // namespace

History::History(int max_steps, size_t max_bytes) : max_steps_(max_steps), max_bytes_(max_bytes) {}

size_t History::Bytes() const {
  size_t n = 0;
  for (const auto& s : undo_) n += s.capacity();
  for (const auto& s : redo_) n += s.capacity();
  return n;
}

// A snapshot: every layer of the world (the cells, the temperatures, ...), compressed together.
std::vector<uint8_t> History::Snapshot(const World& world) const {
  const std::vector<LayerView> layers = world.Layers();
  // After the layers, the rigid bodies as a save's bodies section keeps them, after its size.
  const std::vector<uint8_t> bodies = EncodeBodies(world);
  uint8_t bodies_size[8];
  for (int b = 0; b < 8; ++b)
    bodies_size[b] = static_cast<uint8_t>(uint64_t{bodies.size()} >> (8 * b));
  size_t total = sizeof bodies_size + bodies.size();
  for (const LayerView& l : layers) total += l.Row(0).size() * static_cast<size_t>(l.height);
  std::vector<uint8_t> out;
  detail::Packer packer(out, total, 1, false,
                        [](const std::string&) { UndoFailed("compression failed"); });
  for (const LayerView& l : layers)
    for (int y = 0; y < l.height; ++y) packer.Put(l.Row(y).data(), l.Row(y).size());
  packer.Put(bodies_size, sizeof bodies_size);
  packer.Put(bodies.data(), bodies.size());
  packer.End();
  return std::vector<uint8_t>(out.begin(), out.end());
}

void History::Load(World& world, const std::vector<uint8_t>& snapshot) const {
  const std::vector<LayerView> layers = world.Layers();
  std::vector<std::vector<uint8_t>> contents;
  detail::Unpacker unpacker(
      snapshot, [](const std::string&) { UndoFailed("a snapshot does not fit this world"); });
  for (const LayerView& l : layers) {
    contents.emplace_back(l.Row(0).size() * static_cast<size_t>(l.height));
    unpacker.Read(contents.back().data(), contents.back().size());
  }
  uint8_t bodies_size[8];
  unpacker.Read(bodies_size, sizeof bodies_size);
  uint64_t size = 0;
  for (int b = 0; b < 8; ++b) size |= uint64_t{bodies_size[b]} << (8 * b);
  const uint64_t cells = static_cast<uint64_t>(world.Width()) * world.Height();
  if (size > MaxBodiesBytes(cells)) UndoFailed("a snapshot does not fit this world");
  std::vector<uint8_t> bodies(static_cast<size_t>(size));
  unpacker.Read(bodies.data(), bodies.size());
  unpacker.End();
  for (size_t i = 0; i < layers.size(); ++i) world.RestoreLayer(layers[i].name, contents[i]);
  world.RestoreBodies(DecodeBodies(bodies, "an undo snapshot", cells));
}

// Over the bound, the oldest undo steps go first, then the redo steps furthest away.
void History::Trim() {
  auto over = [&] { return static_cast<int>(undo_.size()) > max_steps_ || Bytes() > max_bytes_; };
  while (!undo_.empty() && over()) undo_.erase(undo_.begin());
  while (!redo_.empty() && Bytes() > max_bytes_) redo_.erase(redo_.begin());
}

void History::Push(const World& world) {
  undo_.push_back(Snapshot(world));
  redo_.clear();
  Trim();
}

bool History::Undo(World& world) {
  return Move(world, undo_, redo_);
}

bool History::Redo(World& world) {
  return Move(world, redo_, undo_);
}

// The world goes back to the last snapshot of `from`, and the world as it was onto `to`.
bool History::Move(World& world, Snapshots& from, Snapshots& to) {
  if (from.empty()) return false;
  std::vector<uint8_t> now = Snapshot(world);
  Load(world, from.back());
  from.pop_back();
  to.push_back(std::move(now));
  Trim();
  return true;
}

}  // namespace sandfall::io
