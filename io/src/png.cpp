// PNG reading and writing through libpng's simplified API, with the size checked before any
// pixel memory is allocated.
#include <png.h>

#include <cstring>

#include "png_chunks.h"
#include "sandfall/io.h"

namespace sandfall::io {

Image DecodePng(std::span<const uint8_t> bytes, const std::string& name) {
  // Before libpng reads a chunk (png_chunks::RunsToIend says why).
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), png_chunks::kSignature, 4) == 0 &&
      !png_chunks::RunsToIend(bytes))
    throw Error(Error::Kind::kInput, name + ": broken PNG (it has no IEND chunk: cut short?)");
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size()))
    throw Error(Error::Kind::kInput, name + ": not a readable PNG (" + image.message + ")");
  if (image.width < 1 || image.height < 1 || image.width > kMaxWorldSide ||
      image.height > kMaxWorldSide) {
    std::string size = std::to_string(image.width) + "x" + std::to_string(image.height);
    png_image_free(&image);
    throw Error(Error::Kind::kInput,
                name + ": image is " + size + ", at most 8192x8192 is allowed");
  }
  image.format = PNG_FORMAT_RGBA;
  Image out(static_cast<int>(image.width), static_cast<int>(image.height));
  if (!png_image_finish_read(&image, nullptr, out.rgba.data(), 0, nullptr)) {
    std::string message = image.message;
    png_image_free(&image);
    throw Error(Error::Kind::kInput, name + ": broken PNG (" + message + ")");
  }
  return out;
}

Image ReadPng(const std::string& path) {
  return DecodePng(ReadFile(path, kMaxPngFileBytes), path);
}

std::vector<uint8_t> EncodePng(const Image& img) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(img.width);
  image.height = static_cast<png_uint_32>(img.height);
  image.format = PNG_FORMAT_RGBA;
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&image, nullptr, &size, 0, img.rgba.data(), 0, nullptr))
    throw Error(Error::Kind::kSystem, std::string("PNG encoding failed: ") + image.message);
  std::vector<uint8_t> bytes(size);
  if (!png_image_write_to_memory(&image, bytes.data(), &size, 0, img.rgba.data(), 0, nullptr))
    throw Error(Error::Kind::kSystem, std::string("PNG encoding failed: ") + image.message);
  bytes.resize(size);
  return bytes;
}

void WritePng(const std::string& path, const Image& image) {
  WriteFileAtomic(path, EncodePng(image));
}

}  // namespace sandfall::io
