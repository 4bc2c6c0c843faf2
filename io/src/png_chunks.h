// The chunks of a PNG file, walked byte by byte: for the creation's own chunk, and to check a file
// runs to its end before libpng reads it. No libpng here, so the web build uses it too.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace sandfall::io::png_chunks {

inline constexpr uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
inline constexpr uint32_t kMaxChunkData = 0x7fffffff;  // the PNG format's bound on a chunk's length

inline uint32_t Be32(const uint8_t* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3];
}

/// One chunk of a PNG, as found in its bytes.
struct Chunk {
  std::string_view type;
  std::span<const uint8_t> data;
  uint32_t crc = 0;
  bool whole = true;  // its data and CRC are inside the file
};

/// Calls `visit` on each chunk after the signature (`b` holds at least that), up to IEND or the end
/// of the file, until it returns false. A chunk whose data runs past the end is visited with
/// `whole` false, and last.
template <typename Visit>
void EachChunk(std::span<const uint8_t> b, Visit&& visit) {
  size_t pos = sizeof kSignature;
  while (b.size() - pos >= 8) {
    const uint32_t length = Be32(&b[pos]);
    Chunk c;
    c.type = std::string_view(reinterpret_cast<const char*>(&b[pos + 4]), 4);
    c.whole =
        length <= kMaxChunkData && length <= b.size() - pos - 8 && b.size() - pos - 8 - length >= 4;
    if (!c.whole) {
      visit(c);
      return;
    }
    c.data = b.subspan(pos + 8, length);
    c.crc = Be32(&b[pos + 8 + length]);
    if (!visit(c) || c.type == "IEND") return;
    pos += 12 + size_t{length};
  }
}

/// Whether the chunks after the signature (as for EachChunk), each inside the file, run to an IEND
/// chunk. libpng reads the pixels without looking for it, so a file cut short after its last pixel
/// chunk would pass; and it makes room for a chunk's length as the file gives it, so a text chunk
/// claiming 2 GB in a file of 700 bytes would have it allocate 2 GB.
inline bool RunsToIend(std::span<const uint8_t> b) {
  bool iend = false;
  EachChunk(b, [&](const Chunk& c) {
    iend = c.whole && c.type == "IEND";
    return c.whole;
  });
  return iend;
}

}  // namespace sandfall::io::png_chunks
