// One zstd frame a piece at a time (packing.h).
#include "packing.h"

#include <zstd_errors.h>

#include <algorithm>

namespace sandfall::io::detail {
namespace {

/// Bytes of one plane gathered (or scattered) at a time: small beside a world, large beside
/// zstd's blocks.
constexpr size_t kBlock = size_t{1} << 16;

}  // namespace

Packer::Packer(std::vector<uint8_t>& out, uint64_t size, int level, bool checksum, PackFailure fail)
    : cctx_(ZSTD_createCCtx(), ZSTD_freeCCtx),
      out_(out),
      used_(out.size()),
      fail_(std::move(fail)) {
  if (!cctx_ || ZSTD_isError(ZSTD_CCtx_setParameter(cctx_.get(), ZSTD_c_compressionLevel, level)) ||
      ZSTD_isError(ZSTD_CCtx_setParameter(cctx_.get(), ZSTD_c_checksumFlag, checksum ? 1 : 0)) ||
      ZSTD_isError(ZSTD_CCtx_setPledgedSrcSize(cctx_.get(), size)))
    fail_("compression failed");
}

void Packer::Feed(const void* data, size_t size, ZSTD_EndDirective mode) {
  ZSTD_inBuffer in{data, size, 0};
  for (;;) {
    // Room for what zstd may give at once, grown by doubling.
    if (out_.size() - used_ < ZSTD_CStreamOutSize())
      out_.resize(std::max(2 * out_.size(), used_ + ZSTD_CStreamOutSize()));
    ZSTD_outBuffer o{out_.data() + used_, out_.size() - used_, 0};
    const size_t left = ZSTD_compressStream2(cctx_.get(), &o, &in, mode);
    used_ += o.pos;
    if (ZSTD_isError(left)) fail_("compression failed");
    if (mode == ZSTD_e_end ? left == 0 : in.pos == in.size) return;
  }
}

void Packer::Put(const void* data, size_t size) {
  Feed(data, size, ZSTD_e_continue);
}

void Packer::PutPlanes(const LayerView& layer) {
  const size_t e = static_cast<size_t>(layer.element_bytes);
  const size_t w = static_cast<size_t>(layer.width);
  std::vector<uint8_t> block(kBlock);
  size_t n = 0;
  for (size_t b = 0; b < e; ++b)
    for (int y = 0; y < layer.height; ++y) {
      const uint8_t* row = layer.Row(y).data();
      for (size_t x = 0; x < w; ++x) {
        block[n++] = row[x * e + b];
        if (n == block.size()) Put(block.data(), n), n = 0;
      }
    }
  Put(block.data(), n);
}

void Packer::End() {
  Feed(nullptr, 0, ZSTD_e_end);
  out_.resize(used_);
}

Unpacker::Unpacker(std::span<const uint8_t> frame, PackFailure fail)
    : dctx_(ZSTD_createDCtx(), ZSTD_freeDCtx),
      in_{frame.data(), frame.size(), 0},
      fail_(std::move(fail)) {
  if (!dctx_) fail_("decompression failed");
}

void Unpacker::Read(void* out, size_t size) {
  ZSTD_outBuffer o{out, size, 0};
  while (o.pos < o.size) {
    const size_t before = o.pos + in_.pos;
    left_ = ZSTD_decompressStream(dctx_.get(), &o, &in_);
    if (ZSTD_isError(left_) && ZSTD_getErrorCode(left_) == ZSTD_error_checksum_wrong)
      fail_("the payload's own checksum does not match: the file is damaged");
    if (ZSTD_isError(left_) || (left_ == 0 && o.pos < o.size) || o.pos + in_.pos == before)
      fail_("the payload does not decompress");
  }
}

void Unpacker::ReadPlanes(uint8_t* out, size_t count, size_t element_bytes) {
  std::vector<uint8_t> block(kBlock);
  for (size_t b = 0; b < element_bytes; ++b)
    for (size_t i = 0; i < count; i += block.size()) {
      const size_t n = std::min(block.size(), count - i);
      Read(block.data(), n);
      for (size_t k = 0; k < n; ++k) out[(i + k) * element_bytes + b] = block[k];
    }
}

void Unpacker::End() {
  // The frame may still have its end (and its checksum) to read: it must give no more bytes.
  while (left_ != 0) {
    uint8_t spare = 0;
    ZSTD_outBuffer o{&spare, 1, 0};
    const size_t before = in_.pos;
    left_ = ZSTD_decompressStream(dctx_.get(), &o, &in_);
    if (ZSTD_isError(left_) && ZSTD_getErrorCode(left_) == ZSTD_error_checksum_wrong)
      fail_("the payload's own checksum does not match: the file is damaged");
    if (ZSTD_isError(left_) || o.pos != 0 || (left_ != 0 && in_.pos == before))
      fail_("the payload does not decompress");
  }
  if (in_.pos != in_.size) fail_("the payload does not decompress");
}

}  // namespace sandfall::io::detail
