// The world's state as named layers of bytes: the cells, then every plane of SANDFALL_PLANES,
// then the fields of every coarse plane of SANDFALL_COARSE_PLANES.
// Saves, undo and the hash go over these, so a plane declared in planes.h, or a system of
// World::Impl registered as a coarse plane, is carried by all of them without a change here.
#include <algorithm>
#include <bit>
#include <cstring>

#include "world_impl.h"

namespace sandfall {
namespace {

constexpr const char* kCellsLayer = "cells";

/// A little-endian host, as every machine sandfall runs on is (x86-64, arm64, WebAssembly): a
/// layer's bytes are its values' own.
static_assert(std::endian::native == std::endian::little, "layers are little-endian bytes");

[[noreturn]] void Refuse(const std::string& what) {
  throw std::invalid_argument(what);
}

template <class T>
LayerView ViewOf(std::string_view name, const detail::Grid& g, const T* origin) {
  return LayerView{name,
                   static_cast<int>(sizeof(T)),
                   1,
                   g.w,
                   g.h,
                   reinterpret_cast<const uint8_t*>(origin),
                   static_cast<std::ptrdiff_t>(g.stride * sizeof(T))};
}

void CheckSize(std::string_view name, const detail::Grid& g, size_t element, size_t bytes) {
  if (bytes != static_cast<size_t>(g.w) * g.h * element)
    Refuse("a layer " + std::string(name) + " of " + std::to_string(bytes) +
           " bytes does not fit a world of " + std::to_string(g.w) + "x" + std::to_string(g.h));
}

/// Replaces a per-cell plane from its packed rows, refusing a value it cannot hold.
template <class Plane>
void RestorePlane(detail::Grid& g, detail::PlaneStore<typename Plane::Value>& plane,
                  std::span<const uint8_t> bytes) {
  using Value = typename Plane::Value;
  CheckSize(Plane::kName, g, sizeof(Value), bytes.size());
  // Every value is checked before any is written, read from the bytes where they are: no copy
  // of a plane of the largest world (256 MB) is made beside it.
  auto value = [&](size_t i) {
    Value v;
    std::memcpy(&v, bytes.data() + i * sizeof(Value), sizeof(Value));
    return v;
  };
  const size_t n = static_cast<size_t>(g.w) * g.h;
  for (size_t i = 0; i < n; ++i)
    if (const std::string bad = Plane::Invalid(value(i)); !bad.empty())
      Refuse("cell " + std::to_string(i) + " has " + bad);
  for (int y = 0; y < g.h; ++y)
    std::memcpy(plane.origin + g.Index(0, y),
                bytes.data() + static_cast<size_t>(y) * g.w * sizeof(Value),
                static_cast<size_t>(g.w) * sizeof(Value));
}

/// Which of a coarse plane's fields is called `name`, or -1.
template <class System>
int CoarseField(const System& system, std::string_view name) {
  const auto names = system.LayerNames();
  for (size_t f = 0; f < names.size(); ++f)
    if (name == names[f]) return static_cast<int>(f);
  return -1;
}

/// Replaces field `f` of a coarse plane from its packed floats, refusing values it cannot hold.
template <class System>
void RestoreCoarse(System& system, int f, std::string_view name, std::span<const uint8_t> bytes) {
  std::vector<float> values(bytes.size() / sizeof(float));
  if (values.size() * sizeof(float) != bytes.size())
    Refuse("a layer " + std::string(name) + " of " + std::to_string(bytes.size()) +
           " bytes is not of 4-byte values");
  std::memcpy(values.data(), bytes.data(), bytes.size());
  if (const std::string bad = system.RestoreLayer(f, values); !bad.empty())
    Refuse("layer " + std::string(name) + ": " + bad);
}

/// The bytes of one cell, gathered into words of 8 for the hash: the cell's, then each plane's.
class Words {
 public:
  explicit Words(uint64_t& h) : h_(h) {}
  void Put(uint64_t bits, int bytes) {
    if (filled_ + bytes > 8) Flush();
    word_ |= bits << (8 * filled_);
    filled_ += bytes;
  }
  void Flush() {
    if (filled_ == 0) return;
    h_ = (h_ ^ word_) * 0x100000001b3ULL;
    word_ = 0, filled_ = 0;
  }

 private:
  uint64_t& h_;
  uint64_t word_ = 0;
  int filled_ = 0;
};

template <class T>
uint64_t Bits(const T& v) {
  static_assert(sizeof(T) <= 8);
  uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof v);
  return bits;
}

}  // namespace

std::vector<LayerInfo> WorldLayers(const WorldDef&) {
  std::vector<LayerInfo> layers{{kCellsLayer, static_cast<int>(sizeof(Cell)), 1}};
#define SANDFALL_PLANE_INFO(Plane, member) \
  layers.push_back({Plane::kName, static_cast<int>(sizeof(Plane::Value)), 1});
  SANDFALL_PLANES(SANDFALL_PLANE_INFO)
#undef SANDFALL_PLANE_INFO
#define SANDFALL_COARSE_INFO(System, member)    \
  for (const char* name : System::LayerNames()) \
    layers.push_back({name, static_cast<int>(sizeof(float)), System::kLayerCell});
  SANDFALL_COARSE_PLANES(SANDFALL_COARSE_INFO)
#undef SANDFALL_COARSE_INFO
  return layers;
}

std::vector<LayerView> World::Layers() const {
  const detail::Grid& g = impl_->grid;
  std::vector<LayerView> layers{ViewOf(kCellsLayer, g, g.cells.origin)};
#define SANDFALL_PLANE_VIEW(Plane, member) \
  layers.push_back(ViewOf(Plane::kName, g, g.member.origin));
  SANDFALL_PLANES(SANDFALL_PLANE_VIEW)
#undef SANDFALL_PLANE_VIEW
#define SANDFALL_COARSE_VIEW(System, member)                                    \
  for (int f = 0; f < static_cast<int>(impl_->member.LayerNames().size()); ++f) \
    layers.push_back(impl_->member.Layer(f));
  SANDFALL_COARSE_PLANES(SANDFALL_COARSE_VIEW)
#undef SANDFALL_COARSE_VIEW
  return layers;
}

void World::RestoreLayer(std::string_view name, std::span<const uint8_t> bytes) {
  detail::Grid& g = impl_->grid;
  if (name == kCellsLayer) {
    CheckSize(name, g, sizeof(Cell), bytes.size());
    std::vector<Cell> cells(static_cast<size_t>(g.w) * g.h);
    std::memcpy(cells.data(), bytes.data(), bytes.size());
    Restore(cells);
    return;
  }
#define SANDFALL_PLANE_RESTORE(Plane, member)   \
  if (name == Plane::kName) {                   \
    RestorePlane<Plane>(g, g.member, bytes);    \
    impl_->MarkOutside(0, 0, g.w - 1, g.h - 1); \
    return;                                     \
  }
  SANDFALL_PLANES(SANDFALL_PLANE_RESTORE)
#undef SANDFALL_PLANE_RESTORE
#define SANDFALL_COARSE_RESTORE(System, member)                 \
  if (const int f = CoarseField(impl_->member, name); f >= 0) { \
    RestoreCoarse(impl_->member, f, name, bytes);               \
    return;                                                     \
  }
  SANDFALL_COARSE_PLANES(SANDFALL_COARSE_RESTORE)
#undef SANDFALL_COARSE_RESTORE
  Refuse("no layer is called \"" + std::string(name) + "\"");
}

void World::ResetLayer(std::string_view name) {
  detail::Grid& g = impl_->grid;
  const detail::Tables& t = impl_->tables();
  if (name == kCellsLayer) {
    for (int y = 0; y < g.h; ++y) std::fill_n(&g.At(0, y), g.w, Cell{});
    impl_->MarkOutside(0, 0, g.w - 1, g.h - 1);
    return;
  }
#define SANDFALL_PLANE_RESET(Plane, member)                                    \
  if (name == Plane::kName) {                                                  \
    for (int y = 0; y < g.h; ++y)                                              \
      for (int x = 0; x < g.w; ++x)                                            \
        g.member.origin[g.Index(x, y)] = Plane::Fresh(t, g.At(x, y).material); \
    impl_->MarkOutside(0, 0, g.w - 1, g.h - 1);                                \
    return;                                                                    \
  }
  SANDFALL_PLANES(SANDFALL_PLANE_RESET)
#undef SANDFALL_PLANE_RESET
#define SANDFALL_COARSE_RESET(System, member)                   \
  if (const int f = CoarseField(impl_->member, name); f >= 0) { \
    impl_->member.ResetLayer(f);                                \
    return;                                                     \
  }
  SANDFALL_COARSE_PLANES(SANDFALL_COARSE_RESET)
#undef SANDFALL_COARSE_RESET
  Refuse("no layer is called \"" + std::string(name) + "\"");
}

// FNV-1a over each cell's bytes, the cell's and then its planes', in words of 8 bytes (one
// word a cell, while the planes are a temperature).
uint64_t World::Hash() const {
  const detail::Grid& g = impl_->grid;
  uint64_t h = 0xcbf29ce484222325ULL;
  Words words(h);
  words.Put(static_cast<uint64_t>(g.w), 8);
  words.Put(static_cast<uint64_t>(g.h), 8);
  for (int y = 0; y < g.h; ++y) {
    for (int x = 0; x < g.w; ++x) {
      const std::ptrdiff_t i = g.Index(x, y);
      words.Put(Bits(g.cells.origin[i]), sizeof(Cell));
#define SANDFALL_PLANE_HASH(Plane, member) \
  words.Put(Bits(g.member.origin[i]), sizeof(Plane::Value));
      SANDFALL_PLANES(SANDFALL_PLANE_HASH)
#undef SANDFALL_PLANE_HASH
      words.Flush();
    }
  }
#define SANDFALL_COARSE_HASH(System, member) h = impl_->member.Hash(h);
  SANDFALL_COARSE_PLANES(SANDFALL_COARSE_HASH)
#undef SANDFALL_COARSE_HASH
  return detail::Mix64(h);
}

}  // namespace sandfall
