// Fuzz target: a .sand save, loaded (with and without dropping unknown materials) and stepped.
// Each input is tried as it is and with its checksum made right, so that mutations get past
// the checksum to the checks behind it.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sandfall/io.h"
#include "sandfall/save.h"

namespace {

void Load(const std::vector<uint8_t>& bytes, bool drop) {
  sandfall::WorldDef def = sandfall::DefaultWorldDef();
  def.materials = sandfall::io::DefaultMaterials();
  try {
    sandfall::io::LoadOptions o;
    int64_t dropped = 0;
    o.drop_unknown = drop, o.dropped = &dropped;
    sandfall::World world = sandfall::io::DecodeWorld(bytes, "fuzz.sand", def, o);
    if (int64_t{world.Width()} * world.Height() <= 256 * 256) world.Step(2);
  } catch (const sandfall::io::Error&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<uint8_t> bytes(data, data + size);
  for (bool drop : {false, true}) Load(bytes, drop);
  if (size >= 8) {
    const uint64_t sum = sandfall::io::SaveChecksum({bytes.data(), size - 8});
    for (int i = 0; i < 8; ++i)
      bytes[size - 8 + static_cast<size_t>(i)] = static_cast<uint8_t>(sum >> (8 * i));
    for (bool drop : {false, true}) Load(bytes, drop);
  }
  return 0;
}
