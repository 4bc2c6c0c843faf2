// Fuzz target: a PNG opened as a world, a creation (the world's save in its chunk) or a scene.
// Each input is tried as it is and with the CRC of its world chunk made right, so that
// mutations get past the CRC to the chunk's fields and the save behind them.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "sandfall/creation.h"
#include "sandfall/io.h"

namespace {

void Open(const std::vector<uint8_t>& bytes) {
  sandfall::WorldDef def = sandfall::DefaultWorldDef();
  def.materials = sandfall::io::DefaultMaterials();
  try {
    sandfall::World world = sandfall::io::WorldFromPng(bytes, "fuzz.png", def);
    if (int64_t{world.Width()} * world.Height() <= 256 * 256) world.Step(2);
  } catch (const sandfall::io::Error&) {
  }
}

/// Rewrites the CRC of the first world chunk whose data lies inside the input; false if none.
bool Reseal(std::vector<uint8_t>& b) {
  size_t pos = 8;
  while (pos + 12 <= b.size()) {
    const size_t length = (size_t{b[pos]} << 24) | (size_t{b[pos + 1]} << 16) |
                          (size_t{b[pos + 2]} << 8) | b[pos + 3];
    if (length > b.size() - pos - 12) return false;
    if (std::memcmp(&b[pos + 4], sandfall::io::kCreationChunk, 4) == 0) {
      const uint32_t crc = sandfall::io::PngCrc({b.data() + pos + 4, length + 4});
      for (int i = 0; i < 4; ++i)
        b[pos + 8 + length + static_cast<size_t>(i)] = static_cast<uint8_t>(crc >> (24 - 8 * i));
      return true;
    }
    pos += 12 + length;
  }
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<uint8_t> bytes(data, data + size);
  Open(bytes);
  if (Reseal(bytes)) Open(bytes);
  return 0;
}
