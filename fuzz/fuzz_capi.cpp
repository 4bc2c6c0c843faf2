// Fuzz target: the C API as the page calls it, driven by the input: its bytes are read as a
// world's size and then a list of calls, each a byte that picks the call and the bytes of its
// arguments (coordinates and radii as whole 32-bit numbers, so far outside the world as well as
// in it; densities and winds as any float's bits). Every call must come back, never crash,
// abort or leak; what each gives is checked for what the header promises.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "sandfall/sandfall.h"

namespace {

/// The input read a field at a time; past its end every field is 0.
class Bytes {
 public:
  Bytes(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  bool Done() const { return at_ >= size_; }
  uint8_t U8() { return at_ < size_ ? data_[at_++] : 0; }
  int32_t I32() {
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= uint32_t{U8()} << (8 * i);
    return static_cast<int32_t>(v);
  }
  /// Mostly a coordinate near a small world, now and then any 32-bit number.
  int Coordinate() {
    const uint8_t kind = U8();
    return kind < 224 ? static_cast<int>(kind) - 32 : I32();
  }
  float F32() {
    const uint32_t v = static_cast<uint32_t>(I32());
    float f;
    std::memcpy(&f, &v, sizeof f);
    return f;
  }
  /// The next `n` bytes as text (fewer at the end).
  std::string Text(size_t n) {
    const size_t take = std::min(n, size_ - std::min(at_, size_));
    std::string s(reinterpret_cast<const char*>(data_ + at_), take);
    at_ += take;
    return s;
  }

 private:
  const uint8_t* data_;
  size_t size_, at_ = 0;
};

/// Dies loudly where the API broke a promise, so that the fuzzer keeps the input.
void Check(bool ok) {
  if (!ok) std::abort();
}

sf_brush Brush(Bytes& in) {
  sf_brush b;
  const uint8_t r = in.U8();
  b.radius = r < 250 ? r % 12 : in.I32();
  b.square = in.U8() & 1;
  const uint8_t d = in.U8();
  b.density = d < 250 ? static_cast<float>(d) / 249.0f : in.F32();
  b.only_over = static_cast<int>(in.U8() % 8) - 1;
  return b;
}

/// A status is one of the three, and a failure leaves a message.
void Status(sf_status s) {
  Check(s == SF_OK || s == SF_ERROR_INPUT || s == SF_ERROR_SYSTEM);
  if (s != SF_OK) Check(sf_last_error()[0] != '\0');
}

/// Replaces `w` with `next` if the call that made it succeeded.
void Replace(sf_world*& w, sf_status s, sf_world* next) {
  Status(s);
  Check((s == SF_OK) == (next != nullptr));
  if (next != nullptr) sf_world_free(w), w = next;
}

/// Saves the world and loads it again (and once damaged by the input).
void SaveAndLoad(sf_world*& w, const sf_materials* m, const sf_world_def& def, Bytes& in) {
  sf_buffer* b = nullptr;
  Status(sf_world_save(w, &b));
  if (b == nullptr) return;
  const size_t size = sf_buffer_size(b);
  Check(sf_is_save(sf_buffer_data(b), size) == 1);
  std::string bytes(reinterpret_cast<const char*>(sf_buffer_data(b)), size);
  sf_buffer_free(b);
  const uint8_t damage = in.U8();
  if (damage < 64 && size > 0) bytes[in.U8() * 97u % size] ^= static_cast<char>(in.U8() | 1);
  sf_world* next = nullptr;
  const sf_status s = sf_world_load(m, reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(),
                                    "fuzz.sand", &def, &next);
  Replace(w, s, next);
}

/// A replay made of the input's next bytes, started (in a world as small as this one's) and
/// played to its end if that is near.
void Replay(sf_world*& w, const sf_materials* m, const sf_world_def& def, Bytes& in) {
  const std::string text = "sandfall-replay 1\nsize 40 30\n" + in.Text(in.U8()) + "\nend 20\n";
  sf_replay* r = nullptr;
  Status(sf_replay_parse(m, text.data(), text.size(), "fuzz.replay", &r));
  if (r == nullptr) return;
  sf_world* next = nullptr;
  if (int64_t{sf_replay_width(r)} * sf_replay_height(r) <= 64 * 64 && sf_replay_end(r) <= 50) {
    const sf_status s = sf_replay_start(r, w, &def, &next);
    Status(s);
    if (next != nullptr) Check(sf_world_replay_finish(next) <= 50);
    Replace(w, s, next);
  }
  sf_replay_free(r);
}

/// One call on the world, picked by the next byte.
void Call(sf_world*& w, const sf_materials* m, const sf_world_def& def, Bytes& in, int& steps) {
  const int material = static_cast<int>(in.U8()) % (sf_materials_count(m) + 2) - 1;
  switch (in.U8() % 20) {
    case 0:
    case 1:
    case 2: {  // strokes of every brush
      const int x0 = in.Coordinate(), y0 = in.Coordinate(), x1 = in.Coordinate(),
                y1 = in.Coordinate();
      const sf_brush b = Brush(in);
      sf_world_begin_stroke(w);
      switch (in.U8() % 4) {
        case 0:
          return Status(sf_world_line(w, x0, y0, x1, y1, material, &b));
        case 1:
          return Status(sf_world_body(w, x0, y0, x1, y1, material, &b));
        case 2:
          return Status(sf_world_spark(w, x0, y0, x1, y1, &b));
        default:
          return Status(sf_world_blow(w, x0, y0, x1, y1, in.F32(), in.F32(), b.radius));
      }
    }
    case 3: {
      const int x0 = in.Coordinate(), y0 = in.Coordinate(), x1 = in.Coordinate(),
                y1 = in.Coordinate();
      const sf_brush b = Brush(in);
      return Status(sf_world_rect(w, x0, y0, x1, y1, material, &b));
    }
    case 4: {
      const int x = in.Coordinate(), y = in.Coordinate();
      return Status(sf_world_fill(w, x, y, material));
    }
    case 5:
      return sf_world_clear(w);
    case 6:
      return void(sf_world_undo(w));
    case 7:
      return void(sf_world_redo(w));
    case 8:
    case 9: {
      const int n = in.U8() % 8;
      if (steps + n > 60) return;
      steps += n;
      return Status(sf_world_step(w, n));
    }
    case 10: {
      const int view = static_cast<int>(in.U8() % 7) - 1;
      const uint8_t* px = sf_world_render(w, view);
      Check((px != nullptr) == (view >= 0 && view <= 4) ||
            std::string(sf_last_error()) == "out of memory");
      return;
    }
    case 11:
      return SaveAndLoad(w, m, def, in);
    case 12: {
      sf_world* next = nullptr;
      int64_t dropped = -1;
      const sf_status s = sf_world_with_materials(w, m, &dropped, &next);
      if (s == SF_OK) Check(dropped == 0);
      return Replace(w, s, next);
    }
    case 13:
      return Replay(w, m, def, in);
    case 14: {
      const int x = in.Coordinate(), y = in.Coordinate();
      const int id = sf_world_material_at(w, x, y);
      Check(id >= -1 && id < sf_materials_count(sf_world_materials(w)));
      Check(std::isfinite(sf_world_temperature_at(w, x, y)));
      Check(std::isfinite(sf_world_pressure_at(w, x, y)));
      Check(std::isfinite(sf_world_wind_at(w, x, y, in.U8() % 3)));
      const int q = sf_world_charge_at(w, x, y);
      Check(q >= -1 && q <= 2);
      return;
    }
    case 15:
      return Check(std::strlen(sf_world_hash_hex(w)) == 16);
    case 16:
      return Check(sf_world_stats_json(w)[0] == '{');
    case 17:
      return Check(sf_world_count(w, material) >= 0);
    case 18:
      return void(sf_world_step_note(w));
    default:
      return Check(sf_world_body_count(w) >= 0 && sf_world_particles(w) >= 0);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Bytes in(data, size);
  sf_world_def def = sf_default_world_def();
  def.bodies = in.U8() & 1;
  def.width = 1 + in.U8() % 64, def.height = 1 + in.U8() % 48;
  def.seed = in.U8();
  sf_materials* m = sf_materials_default();
  sf_world* w = nullptr;
  Status(sf_world_create(m, &def, &w));
  Check(w != nullptr);
  int steps = 0;
  for (int calls = 0; calls < 200 && !in.Done(); ++calls) Call(w, m, def, in, steps);
  sf_world_free(w);
  sf_materials_free(m);
  return 0;
}
