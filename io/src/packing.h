// One zstd frame written or read a piece at a time, for saves and undo snapshots: a world's
// layers go into the frame (or come out of it) a block at a time, so that no copy of the whole
// world is made beside it.
#pragma once

#include <zstd.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "sandfall/engine.h"

namespace sandfall::io::detail {

/// What to do when packing or unpacking fails: throw, with what is wrong ("the payload does not
/// decompress").
using PackFailure = std::function<void(const std::string& what)>;

/// Compresses what it is given into one frame appended to `out` (which holds more than it
/// should until End).
class Packer {
 public:
  /// A frame of `size` bytes of content (said in its header), at zstd's `level`, with zstd's
  /// checksum of the content if `checksum`.
  Packer(std::vector<uint8_t>& out, uint64_t size, int level, bool checksum, PackFailure fail);
  void Put(const void* data, size_t size);
  /// A layer's elements as byte planes: byte 0 of every element, row by row, then byte 1 of
  /// every element, and so on (materials come in runs and high bytes repeat: each plane packs
  /// far better than the elements would).
  void PutPlanes(const LayerView& layer);
  /// Ends the frame.
  void End();

 private:
  void Feed(const void* data, size_t size, ZSTD_EndDirective mode);
  std::unique_ptr<ZSTD_CCtx, size_t (*)(ZSTD_CCtx*)> cctx_;
  std::vector<uint8_t>& out_;
  size_t used_;  // bytes of out_ written
  PackFailure fail_;
};

/// Decompresses one frame a piece at a time.
class Unpacker {
 public:
  Unpacker(std::span<const uint8_t> frame, PackFailure fail);
  /// The next `size` bytes of the content, or fails (the frame ends before them, is damaged, or
  /// its checksum does not match).
  void Read(void* out, size_t size);
  /// The next `count` elements of `element_bytes` each, stored as byte planes (Packer::PutPlanes),
  /// into `out` element after element.
  void ReadPlanes(uint8_t* out, size_t count, size_t element_bytes);
  /// Fails unless the frame ends here, and all of the input with it.
  void End();

 private:
  std::unique_ptr<ZSTD_DCtx, size_t (*)(ZSTD_DCtx*)> dctx_;
  ZSTD_inBuffer in_;
  size_t left_ = 1;  // what zstd still expects of the frame; 0 once it is whole
  PackFailure fail_;
};

}  // namespace sandfall::io::detail
