// The renderer: a palette per material and shade, fire colours by age, and a soft glow
// computed at quarter resolution.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "sandfall/render.h"

namespace sandfall::render {
namespace {

struct Rgb {
  float r, g, b;
};

constexpr int kShades = 16;
constexpr int kGlowScale = 4;  // glow is computed on blocks of 4x4 cells

Rgb Unpack(uint32_t c) {
  return {static_cast<float>((c >> 16) & 0xFF), static_cast<float>((c >> 8) & 0xFF),
          static_cast<float>(c & 0xFF)};
}

Rgb Lerp(Rgb a, Rgb b, float t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}

uint8_t Byte(float v) {
  return static_cast<uint8_t>(std::clamp(v, 0.0f, 255.0f));
}

/// Four bytes R, G, B, A = 255 as they lie in the picture, whatever the machine's byte order.
uint32_t Pixel(Rgb c) {
  const uint8_t bytes[4] = {Byte(c.r), Byte(c.g), Byte(c.b), 255};
  uint32_t p;
  std::memcpy(&p, bytes, sizeof p);
  return p;
}

/// Flame colour by heat 0..1: deep red, orange, yellow, near white.
Rgb FlameColor(float heat) {
  static const Rgb stops[] = {{90, 10, 4}, {220, 60, 10}, {255, 150, 30}, {255, 230, 150}};
  heat = std::clamp(heat, 0.0f, 0.999f) * 3.0f;
  int i = static_cast<int>(heat);
  return Lerp(stops[i], stops[i + 1], heat - static_cast<float>(i));
}

/// The Draper point, degrees C: where everything starts to glow dull red.
constexpr float kGlowsAt = 480.0f;

/// Incandescence: what a hot body's own light adds, by temperature. Nothing below kGlowsAt,
/// then red, orange, yellow, and near white by 1500 C. Returns the colour and how much of it
/// shows.
std::pair<Rgb, float> Incandescence(float celsius) {
  if (celsius < kGlowsAt) return {{0, 0, 0}, 0.0f};
  const float heat = std::clamp((celsius - kGlowsAt) / 1020.0f, 0.0f, 1.0f);
  return {FlameColor(0.15f + 0.85f * heat), std::min(1.0f, 0.35f + 0.9f * heat)};
}

constexpr HeatStop kHeatStops[] = {
    {-60.0f, 0x2030c0, "blue"},   {0.0f, 0x40b0ff, "cyan"},     {22.0f, 0x283040, "grey"},
    {100.0f, 0x30c050, "green"},  {300.0f, 0xf0e040, "yellow"}, {800.0f, 0xff6020, "orange"},
    {1500.0f, 0xffffff, "white"},
};

uint32_t Hash32(uint32_t v) {
  v ^= v >> 16;
  v *= 0x7feb352dU;
  v ^= v >> 15;
  v *= 0x846ca68bU;
  return v ^ (v >> 16);
}

/// The ticks of a full life of a gas or fire particle's timer (kept in ticks of
/// ceil(life_max / 255) steps, as the engine does); 0 for one that lives forever.
int LifeTicks(const MaterialDef& m) {
  if (m.life_max <= 0) return 0;
  const int scale = std::max(1, (m.life_max + 254) / 255);
  return std::max(1, m.life_max / scale);
}

/// Share of its life a particle of a material of `ticks` (LifeTicks) has left, from its timer.
float LifeLeft(int ticks, uint8_t timer) {
  if (ticks == 0) return 1.0f;
  return std::min(1.0f, static_cast<float>(timer) / static_cast<float>(ticks));
}

/// Per-material palettes: each shade a slightly different brightness and warmth.
struct Palette {
  std::vector<std::array<Rgb, kShades>> colors;
  std::vector<float> glow;
  std::vector<float> powered_glow;
  std::vector<uint8_t> conducts;
  std::vector<Kind> kind;
  std::vector<int> life_ticks;                        // LifeTicks
  std::vector<std::array<uint32_t, kShades>> pixels;  // colors as they are written (Pixel)
  // kPlain: drawn as its pixels alone unless burning or hot; kPlainUncharged: the same while it
  // holds no charge (a conductor); 0: worked out cell by cell (Lit).
  static constexpr uint8_t kPlain = 1, kPlainUncharged = 2;
  std::vector<uint8_t> plain;
  explicit Palette(const MaterialTable& table);
};

Palette::Palette(const MaterialTable& table) {
  colors.resize(256);
  pixels.resize(256);
  plain.assign(256, 0);
  glow.assign(256, 0.0f);
  powered_glow.assign(256, 0.0f);
  conducts.assign(256, 0);
  kind.assign(256, Kind::kStatic);
  life_ticks.assign(256, 0);
  for (int id = 0; id < table.Size(); ++id) {
    const MaterialDef& m = table.Def(id);
    Rgb base = Unpack(m.color);
    for (int s = 0; s < kShades; ++s) {
      float t = (static_cast<float>(s) / (kShades - 1) - 0.5f) * 2.0f * m.shade;
      colors[static_cast<size_t>(id)][static_cast<size_t>(s)] = {
          base.r * (1.0f + t * 1.05f), base.g * (1.0f + t), base.b * (1.0f + t * 0.95f)};
    }
    glow[static_cast<size_t>(id)] = m.glow;
    powered_glow[static_cast<size_t>(id)] = m.powered_glow;
    kind[static_cast<size_t>(id)] = m.kind;
    life_ticks[static_cast<size_t>(id)] = LifeTicks(m);
    conducts[static_cast<size_t>(id)] = m.conducts > 0.0f || !m.toggled_by.empty();
    for (int s = 0; s < kShades; ++s)
      pixels[static_cast<size_t>(id)][static_cast<size_t>(s)] =
          Pixel(colors[static_cast<size_t>(id)][static_cast<size_t>(s)]);
    const bool shines = m.kind == Kind::kFire || m.kind == Kind::kGas || m.glow != 0.0f;
    plain[static_cast<size_t>(id)] = shines                                   ? 0
                                     : conducts[static_cast<size_t>(id)] != 0 ? kPlainUncharged
                                                                              : kPlain;
  }
}

/// The palette of `table`, built the first time this thread draws with it and kept while the
/// table lives. A palette is known by its table itself (a weak_ptr to it), not by its address,
/// which a table made after another was freed may take again; and each live table keeps its
/// own, so worlds of different tables drawn in turn do not build theirs at every frame.
const Palette& PaletteOf(const std::shared_ptr<const MaterialTable>& table) {
  struct Kept {
    std::weak_ptr<const MaterialTable> table;
    std::unique_ptr<Palette> palette;
  };
  static thread_local std::vector<Kept> kept;
  for (const Kept& k : kept)
    if (k.table.lock() == table) return *k.palette;
  std::erase_if(kept, [](const Kept& k) { return k.table.expired(); });
  kept.push_back({table, std::make_unique<Palette>(*table)});
  return *kept.back().palette;
}

}  // namespace

std::span<const HeatStop> HeatLegend() {
  return kHeatStops;
}

std::string HeatLegendText() {
  std::string text;
  for (const HeatStop& s : kHeatStops) {
    if (!text.empty()) text += ", ";
    char degrees[16];
    std::snprintf(degrees, sizeof degrees, "%g", static_cast<double>(s.celsius));
    text += std::string(s.name) + " " + degrees + " C";
  }
  return text;
}

uint32_t HeatColor(float celsius) {
  const auto& s = kHeatStops;
  const size_t n = std::size(s);
  if (!(celsius > s[0].celsius)) return s[0].rgb;
  for (size_t i = 1; i < n; ++i) {
    if (celsius > s[i].celsius) continue;
    const float t = (celsius - s[i - 1].celsius) / (s[i].celsius - s[i - 1].celsius);
    const Rgb c = Lerp(Unpack(s[i - 1].rgb), Unpack(s[i].rgb), t);
    return (uint32_t{Byte(c.r)} << 16) | (uint32_t{Byte(c.g)} << 8) | Byte(c.b);
  }
  return s[n - 1].rgb;
}

namespace {

/// Digits and a minus sign, 3x5 pixels each, row by row from the top, for the legend.
constexpr uint16_t kGlyphs[11] = {
    0b111101101101111, 0b010110010010111, 0b111001111100111, 0b111001111001111,
    0b101101111001001, 0b111100111001111, 0b111100111101111, 0b111001001001001,
    0b111101111101111, 0b111101111001111, 0b000000111000000,
};

/// Writes `text` (digits and '-') with its left edge at x and its top at y, clipped.
void Label(std::span<uint8_t> rgba, int w, int h, int x, int y, const std::string& text) {
  for (char ch : text) {
    const uint16_t g = ch == '-' ? kGlyphs[10] : kGlyphs[ch - '0'];
    for (int gy = 0; gy < 5; ++gy)
      for (int gx = 0; gx < 3; ++gx) {
        if (!((g >> (14 - gy * 3 - gx)) & 1)) continue;
        const int px = x + gx, py = y + gy;
        if (px < 0 || py < 0 || px >= w || py >= h) continue;
        uint8_t* o = &rgba[(static_cast<size_t>(py) * w + px) * 4];
        o[0] = o[1] = o[2] = 255;
      }
    x += 4;
  }
}

/// The heat view: each cell's temperature (air dimmer than particles).
void RenderHeat(const World& world, std::span<uint8_t> rgba) {
  const int w = world.Width(), h = world.Height();
  const CellView cells = world.Cells();
  const TemperatureView temps = world.Temperatures();
  for (int y = 0; y < h; ++y) {
    uint8_t* out = &rgba[static_cast<size_t>(y) * w * 4];
    for (int x = 0; x < w; ++x) {
      Rgb c = Unpack(HeatColor(temps.At(x, y)));
      if (cells.At(x, y).material == 0) c = Lerp({0, 0, 0}, c, 0.55f);
      out[x * 4 + 0] = Byte(c.r), out[x * 4 + 1] = Byte(c.g), out[x * 4 + 2] = Byte(c.b);
      out[x * 4 + 3] = 255;
    }
  }
}

/// The electric view: the world dimmed to a fifth, what conducts (and a battery, a spark) in its
/// own colour at half, a pulse bright yellow, a cell resting after one blue.
void RenderElectric(const World& world, const Palette& palette, std::span<uint8_t> rgba) {
  const int w = world.Width(), h = world.Height();
  const CellView cells = world.Cells();
  const MaterialTable& table = world.Materials();
  for (int y = 0; y < h; ++y) {
    uint8_t* out = &rgba[static_cast<size_t>(y) * w * 4];
    for (int x = 0; x < w; ++x) {
      const Cell& cell = cells.At(x, y);
      Rgb c{6, 7, 10};
      if (cell.material != 0) {
        const Rgb base = palette.colors[cell.material][static_cast<size_t>(cell.shade >> 4)];
        const bool electric =
            palette.conducts[cell.material] != 0 || !table.Def(cell.material).behavior.empty();
        c = Lerp({0, 0, 0}, base, electric ? 0.55f : 0.18f);
        switch (world.ChargeAt(x, y)) {
          case Charge::kPulse:
            c = {255, 236, 96};
            break;
          case Charge::kResting:
            c = {60, 110, 255};
            break;
          case Charge::kNone:
            break;
        }
      }
      out[x * 4 + 0] = Byte(c.r), out[x * 4 + 1] = Byte(c.g), out[x * 4 + 2] = Byte(c.b);
      out[x * 4 + 3] = 255;
    }
  }
}

}  // namespace

std::pair<uint32_t, float> AirColor(float pressure) {
  const float share = std::min(1.0f, std::abs(pressure) / kAirViewFull);
  // A square root: a faint wave far from a blast still shows.
  return {pressure >= 0.0f ? 0xff5a28u : 0x3c78ffu, std::sqrt(share)};
}

namespace {

/// The air view: the world as drawn, dimmed; over it each air cell's pressure as a colour, and
/// every other air cell's wind as a short line from its centre, longer and brighter the
/// stronger, its far end brightest (the way the wind blows).
void RenderAir(const World& world, std::span<uint8_t> rgba, const RenderOptions& options) {
  const int w = world.Width(), h = world.Height();
  RenderOptions plain = options;
  plain.view = View::kMaterials;
  Render(world, rgba, plain);
  for (int y = 0; y < h; ++y) {
    uint8_t* out = &rgba[static_cast<size_t>(y) * w * 4];
    for (int x = 0; x < w; ++x) {
      const AirSample a = world.AirAt(x, y);
      Rgb c = Lerp({0, 0, 0},
                   Rgb{static_cast<float>(out[x * 4]), static_cast<float>(out[x * 4 + 1]),
                       static_cast<float>(out[x * 4 + 2])},
                   a.blocked ? 0.6f : 0.3f);
      const auto [rgb, cover] = AirColor(a.pressure);
      c = Lerp(c, Unpack(rgb), 0.85f * cover);
      out[x * 4 + 0] = Byte(c.r), out[x * 4 + 1] = Byte(c.g), out[x * 4 + 2] = Byte(c.b);
    }
  }
  auto plot = [&](int x, int y, float bright) {
    if (x < 0 || y < 0 || x >= w || y >= h) return;
    uint8_t* o = &rgba[(static_cast<size_t>(y) * w + x) * 4];
    const Rgb c =
        Lerp({static_cast<float>(o[0]), static_cast<float>(o[1]), static_cast<float>(o[2])},
             {255, 255, 255}, bright);
    o[0] = Byte(c.r), o[1] = Byte(c.g), o[2] = Byte(c.b);
  };
  constexpr int kSpacing = 2 * kAirCell;
  for (int cy = kSpacing / 2; cy < h; cy += kSpacing) {
    for (int cx = kSpacing / 2; cx < w; cx += kSpacing) {
      const AirSample a = world.AirAt(cx, cy);
      const float speed = std::sqrt(a.wind_x * a.wind_x + a.wind_y * a.wind_y);
      if (speed < 0.02f || a.blocked) continue;
      const float len = std::min(static_cast<float>(kSpacing - 1), 1.5f + 6.0f * speed);
      const float bright = std::min(1.0f, 0.35f + speed);
      const int n = static_cast<int>(std::ceil(len));
      for (int i = 0; i <= n; ++i) {
        const float t = static_cast<float>(i) / static_cast<float>(n);
        plot(cx + static_cast<int>(std::lround(a.wind_x / speed * len * t)),
             cy + static_cast<int>(std::lround(a.wind_y / speed * len * t)),
             bright * (0.4f + 0.6f * t));
      }
    }
  }
}

}  // namespace

namespace {

// The legends: a strip of kLegendRows rows, the labels (3x5 digits) above a bar 6 rows tall.

/// The heat view's legend: a bar from the coldest stop to the hottest, a tick and its
/// temperature at each stop.
void DrawHeatLegend(std::span<uint8_t> rgba, int w) {
  const int h = kLegendRows, bar = 6;
  if (w < 16) return;
  const auto& s = kHeatStops;
  const size_t n = std::size(s);
  for (int x = 0; x < w; ++x) {
    // Evenly spaced stops along the bar, so the cold end is as readable as the hot one.
    const float pos = static_cast<float>(x) / static_cast<float>(w - 1) * static_cast<float>(n - 1);
    const size_t i = std::min(n - 2, static_cast<size_t>(pos));
    const float t =
        s[i].celsius + (s[i + 1].celsius - s[i].celsius) * (pos - static_cast<float>(i));
    const Rgb c = Unpack(HeatColor(t));
    const bool tick =
        std::abs(pos - std::round(pos)) * static_cast<float>(w) / static_cast<float>(n - 1) < 0.5f;
    for (int y = h - bar; y < h; ++y) {
      uint8_t* out = &rgba[(static_cast<size_t>(y) * w + x) * 4];
      const bool edge = y == h - bar;
      const Rgb v = tick || edge ? Rgb{255, 255, 255} : c;
      out[0] = Byte(v.r), out[1] = Byte(v.g), out[2] = Byte(v.b), out[3] = 255;
    }
  }
  // Each stop's temperature above its tick, when there is room for the labels.
  if (w < 7 * 24) return;
  for (size_t i = 0; i < n; ++i) {
    const std::string text = std::to_string(static_cast<int>(s[i].celsius));
    const int width = static_cast<int>(text.size()) * 4 - 1;
    const int tick = static_cast<int>(
        std::lround(static_cast<float>(i) * static_cast<float>(w - 1) / static_cast<float>(n - 1)));
    const int x = std::clamp(tick - width / 2, 0, w - width);
    Label(rgba, w, h, x, h - bar - 7, text);
  }
}

/// The air view's legend: a bar of pressure from -kAirViewFull (left) to +kAirViewFull.
void DrawAirLegend(std::span<uint8_t> rgba, int w) {
  const int h = kLegendRows, bar = 6;
  if (w < 16) return;
  for (int x = 0; x < w; ++x) {
    const float p =
        kAirViewFull * (2.0f * static_cast<float>(x) / static_cast<float>(w - 1) - 1.0f);
    const auto [rgb, cover] = AirColor(p);
    const Rgb c = Lerp({0, 0, 0}, Unpack(rgb), cover);
    const bool tick = x == 0 || x == w - 1 || x == (w - 1) / 2;
    for (int y = h - bar; y < h; ++y) {
      uint8_t* out = &rgba[(static_cast<size_t>(y) * w + x) * 4];
      const Rgb v = tick || y == h - bar ? Rgb{255, 255, 255} : c;
      out[0] = Byte(v.r), out[1] = Byte(v.g), out[2] = Byte(v.b), out[3] = 255;
    }
  }
  if (w < 48) return;
  const std::string full = std::to_string(static_cast<int>(kAirViewFull));
  Label(rgba, w, h, 1, h - bar - 7, "-" + full);
  Label(rgba, w, h, (w - 1) / 2 - 1, h - bar - 7, "0");
  Label(rgba, w, h, w - 1 - 4 * static_cast<int>(full.size()), h - bar - 7, full);
}

}  // namespace

bool HasLegend(View view) {
  return view == View::kHeat || view == View::kAir;
}

void RenderLegend(View view, int width, std::span<uint8_t> rgba) {
  for (size_t i = 0; i < rgba.size(); i += 4)
    rgba[i] = rgba[i + 1] = rgba[i + 2] = 0, rgba[i + 3] = 255;
  if (view == View::kHeat) DrawHeatLegend(rgba, width);
  if (view == View::kAir) DrawAirLegend(rgba, width);
}

namespace {

/// Four floats worked on at once (GCC's and Clang's vector extension): a colour's red, green
/// and blue, and a fourth that stays 0 (or a pixel's alpha). Each lane's arithmetic is the
/// scalar one, so the results are the same to the bit.
using Float4 = float __attribute__((vector_size(16)));
using Int4 = int32_t __attribute__((vector_size(16)));
using Byte4 = uint8_t __attribute__((vector_size(4)));

/// Byte() of each lane: clamped to 0..255 (std::clamp's comparisons), cut to a whole number.
Byte4 Bytes(Float4 v) {
  const Float4 lo{0, 0, 0, 0}, hi{255, 255, 255, 255};
  v = v < lo ? lo : (hi < v ? hi : v);
  return __builtin_convertvector(__builtin_convertvector(v, Int4), Byte4);
}

/// Runs draw(y0, y1) over rows [0, rows) cut into bands of whole multiples of `align` rows, on
/// the world's threads when it has more than one and there are rows enough to share. Each row
/// is drawn as it would be alone, so the picture does not depend on the threads.
void InBands(const World& world, bool threads, int rows, int align,
             const std::function<void(int, int)>& draw) {
  // A band is at least this many rows: waking a thread costs about as much as drawing them.
  constexpr int kLeastBand = 32;
  const int most = threads ? world.Threads() * 4 : 1;
  const int bands = std::clamp(rows / kLeastBand, 1, most);
  if (bands == 1) {
    draw(0, rows);
    return;
  }
  const int per = (rows / bands + align - 1) / align * align;
  world.RunOnThreads(bands, [&](int b) {
    const int y0 = std::min(rows, b * per), y1 = b + 1 == bands ? rows : std::min(rows, y0 + per);
    if (y0 < y1) draw(y0, y1);
  });
}

/// The blocks that may hold light, inclusive: empty until a block is added.
struct LitBlocks {
  int x0 = std::numeric_limits<int>::max(), y0 = std::numeric_limits<int>::max();
  int x1 = -1, y1 = -1;
  void Add(int bx, int by) {
    x0 = std::min(x0, bx), x1 = std::max(x1, bx);
    y0 = std::min(y0, by), y1 = std::max(y1, by);
  }
  void Add(const LitBlocks& o) {
    if (o.x1 < 0) return;
    Add(o.x0, o.y0);
    Add(o.x1, o.y1);
  }
};

/// The light the particles give off, summed over blocks of kGlowScale x kGlowScale cells, and
/// the rectangle of blocks outside which there is none: the blur and the adding read and write
/// only that, widened by the blur's reach, so a small fire costs little in a large world. Rows
/// of blocks are independent, so bands of them are drawn, blurred and added on threads of
/// their own (InBands), each band noting its own lit blocks, merged after.
class Glow {
 public:
  Glow(const World& world, bool threads, int w, int h)
      : world_(world),
        threads_(threads),
        w_(w),
        h_(h),
        gw_((w + kGlowScale - 1) / kGlowScale),
        gh_((h + kGlowScale - 1) / kGlowScale),
        light_(static_cast<size_t>(gw_) * gh_, Float4{0, 0, 0, 0}) {}

  /// Adds a cell's light; `lit` is the drawing band's own.
  void Add(int x, int y, Rgb color, float emit, LitBlocks& lit) {
    const int bx = x / kGlowScale, by = y / kGlowScale;
    At(light_, bx, by) += Float4{color.r, color.g, color.b, 0} * emit;
    lit.Add(bx, by);
  }
  /// Takes in a band's lit blocks, once its rows are drawn.
  void Lit(const LitBlocks& lit) { lit_.Add(lit); }
  bool Empty() const { return lit_.x1 < 0; }
  void Blur();
  void AddTo(std::span<uint8_t> rgba) const;

 private:
  static constexpr int kReach = 2;  // the box blurred with is 2 * kReach + 1 blocks wide
  Float4& At(std::vector<Float4>& v, int bx, int by) const {
    return v[static_cast<size_t>(by) * gw_ + bx];
  }
  void BlurAcross(std::vector<Float4>& to);
  void BlurDown(const std::vector<Float4>& from);
  void Columns(std::vector<int>& b0, std::vector<int>& b1, std::vector<float>& t, int& px0,
               int& px1) const;
  void AddRows(std::span<uint8_t> rgba, int y0, int y1, const std::vector<int>& b0,
               const std::vector<int>& b1, const std::vector<float>& t, int px0, int px1) const;

  const World& world_;
  bool threads_;
  int w_, h_, gw_, gh_;
  std::vector<Float4> light_;
  LitBlocks lit_;
};

/// Box sums across the lit rows into `to`, which widens the lit rectangle by the reach.
void Glow::BlurAcross(std::vector<Float4>& to) {
  lit_.x0 = std::max(0, lit_.x0 - kReach), lit_.x1 = std::min(gw_ - 1, lit_.x1 + kReach);
  InBands(world_, threads_, lit_.y1 - lit_.y0 + 1, 1, [&](int r0, int r1) {
    for (int y = lit_.y0 + r0; y < lit_.y0 + r1; ++y)
      for (int x = lit_.x0; x <= lit_.x1; ++x) {
        Float4 s{0, 0, 0, 0};
        for (int k = std::max(0, x - kReach); k <= std::min(gw_ - 1, x + kReach); ++k)
          s += At(light_, k, y);
        At(to, x, y) = s;
      }
  });
}

/// Box sums down the columns of `from` back into the light, widening the rectangle the same way.
void Glow::BlurDown(const std::vector<Float4>& from) {
  lit_.y0 = std::max(0, lit_.y0 - kReach), lit_.y1 = std::min(gh_ - 1, lit_.y1 + kReach);
  InBands(world_, threads_, lit_.y1 - lit_.y0 + 1, 1, [&](int r0, int r1) {
    for (int y = lit_.y0 + r0; y < lit_.y0 + r1; ++y)
      for (int x = lit_.x0; x <= lit_.x1; ++x) {
        Float4 s{0, 0, 0, 0};
        for (int k = std::max(0, y - kReach); k <= std::min(gh_ - 1, y + kReach); ++k)
          s += from[static_cast<size_t>(k) * gw_ + x];
        At(light_, x, y) = s;
      }
  });
}

/// Blurs the light twice with a box of 5 blocks, across then down. Outside the lit rectangle
/// every sum is of zeros, so leaving it out changes no value.
void Glow::Blur() {
  std::vector<Float4> tmp(light_.size(), Float4{0, 0, 0, 0});
  for (int pass = 0; pass < 2; ++pass) {
    BlurAcross(tmp);
    BlurDown(tmp);
  }
}

/// Each pixel column's two block columns and its weight between them (bilinear between block
/// centres), and the first and last pixel columns the lit blocks reach.
void Glow::Columns(std::vector<int>& b0, std::vector<int>& b1, std::vector<float>& t, int& px0,
                   int& px1) const {
  px0 = w_, px1 = -1;
  for (int x = 0; x < w_; ++x) {
    const float gx = (static_cast<float>(x) + 0.5f) / kGlowScale - 0.5f;
    const int c0 = std::clamp(static_cast<int>(std::floor(gx)), 0, gw_ - 1);
    const int c1 = std::min(c0 + 1, gw_ - 1);
    b0[static_cast<size_t>(x)] = c0, b1[static_cast<size_t>(x)] = c1;
    t[static_cast<size_t>(x)] = std::clamp(gx - static_cast<float>(c0), 0.0f, 1.0f);
    if (c1 >= lit_.x0 && c0 <= lit_.x1) px0 = std::min(px0, x), px1 = x;
  }
}

Float4 Lerp(Float4 a, Float4 b, float t) {
  return a + (b - a) * t;
}

/// A pixel's four bytes plus `light`, each clamped to 0..255 and cut to a whole number.
void AddLight(uint8_t* pixel, Float4 light) {
  Byte4 bytes;
  std::memcpy(&bytes, pixel, sizeof bytes);
  bytes = Bytes(__builtin_convertvector(bytes, Float4) + light);
  std::memcpy(pixel, &bytes, sizeof bytes);
}

/// Adds the blurred light to the picture, bilinear between block centres: across each of the two
/// block rows about a pixel row, then down between them.
void Glow::AddTo(std::span<uint8_t> rgba) const {
  const size_t w = static_cast<size_t>(w_);
  std::vector<int> b0(w), b1(w);
  std::vector<float> t(w);
  int px0, px1;
  Columns(b0, b1, t, px0, px1);
  InBands(world_, threads_, h_, 1,
          [&](int y0, int y1) { AddRows(rgba, y0, y1, b0, b1, t, px0, px1); });
}

/// AddTo's pixel rows y0 .. y1 - 1, with block rows blended across kept for the next row.
void Glow::AddRows(std::span<uint8_t> rgba, int y0, int y1, const std::vector<int>& b0,
                   const std::vector<int>& b1, const std::vector<float>& t, int px0,
                   int px1) const {
  // Each block summed 16 cells, and the two blurs summed (2r+1)^4 blocks: `norm` turns that
  // into the average light around a cell, times the glow's strength.
  const float strength = 6.0f;
  const float norm = strength / (static_cast<float>(kGlowScale * kGlowScale) * 625.0f);
  const size_t w = static_cast<size_t>(w_);
  std::vector<Float4> rows[2] = {std::vector<Float4>(w), std::vector<Float4>(w)};
  int held[2] = {-1, -1};  // the block row each of `rows` holds, blended across
  auto across = [&](int by, int keep) -> const Float4* {
    for (int s = 0; s < 2; ++s)
      if (held[s] == by) return rows[s].data();
    const int s = held[0] == keep ? 1 : 0;
    held[s] = by;
    const Float4* blocks = &light_[static_cast<size_t>(by) * gw_];
    for (int x = px0; x <= px1; ++x) {
      const size_t i = static_cast<size_t>(x);
      rows[s][i] = Lerp(blocks[b0[i]], blocks[b1[i]], t[i]);
    }
    return rows[s].data();
  };
  for (int y = y0; y < y1; ++y) {
    const float gy = (static_cast<float>(y) + 0.5f) / kGlowScale - 0.5f;
    const int by0 = std::clamp(static_cast<int>(std::floor(gy)), 0, gh_ - 1);
    const int by1 = std::min(by0 + 1, gh_ - 1);
    if (by1 < lit_.y0 || by0 > lit_.y1) continue;
    const float ty = std::clamp(gy - static_cast<float>(by0), 0.0f, 1.0f);
    const Float4* a = across(by0, by1);
    const Float4* b = across(by1, by0);
    uint8_t* out = &rgba[static_cast<size_t>(y) * w * 4];
    for (int x = px0; x <= px1; ++x) AddLight(out + x * 4, Lerp(a[x], b[x], ty) * norm);
  }
}

/// What drawing the world's rows reads: its cells, their temperatures and their charges.
struct Frame {
  const World& world;
  const Palette& palette;
  int width;
  uint32_t step;  // the world's step count, which the flames flicker with
  CellView cells;
  TemperatureView temps;
  const uint8_t* charges;  // the charge plane: 4 bytes a cell, all zero where none ever was
  std::ptrdiff_t charge_stride;
  Glow* glow;  // where the light goes, if there is to be glow

  Frame(const World& w, const Palette& p, Glow* g)
      : world(w),
        palette(p),
        width(w.Width()),
        step(static_cast<uint32_t>(w.StepCount())),
        cells(w.Cells()),
        temps(w.Temperatures()),
        glow(g) {
    for (const LayerView& layer : w.Layers())
      if (layer.name == "charge") charges = layer.origin, charge_stride = layer.stride;
  }
  bool Uncharged(int x, int y) const {
    uint32_t v;
    std::memcpy(&v, charges + y * charge_stride + static_cast<std::ptrdiff_t>(x) * 4, sizeof v);
    return v == 0;
  }
};

/// A particle's colour and the light it gives off, when it is more than its shade's colour: a
/// flame, a burning or hot particle, a conductor, a light, a gas over the sky behind it.
std::pair<Rgb, float> Lit(const Frame& f, Cell c, int x, int y, Rgb sky, float celsius) {
  const Palette& palette = f.palette;
  const Kind kind = palette.kind[c.material];
  Rgb color = palette.colors[c.material][static_cast<size_t>(c.shade >> 4)];
  float emit = 0.0f;
  auto flicker = [&] {
    const uint32_t v = Hash32(f.step * 0x9e3779b1U ^ static_cast<uint32_t>(y * f.width + x));
    return static_cast<float>(v & 0xFF);
  };
  if (kind == Kind::kFire) {
    const float age = LifeLeft(palette.life_ticks[c.material], c.timer);
    const float heat = 0.25f + 0.6f * age + 0.25f * flicker() / 255.0f;
    color = FlameColor(heat);
    emit = palette.glow[c.material];
  } else if (c.Burning()) {
    const float heat = 0.35f + 0.5f * flicker() / 255.0f;
    color = Lerp(color, FlameColor(heat), 0.7f);
    emit = 0.6f;
  } else if (palette.glow[c.material] > 0.0f) {
    emit = palette.glow[c.material];
  }
  // A pulse shows as a spark's bright yellow; a lamp holding charge is lit.
  if (palette.conducts[c.material] != 0) {
    const Charge q = f.world.ChargeAt(x, y);
    if (q == Charge::kPulse) {
      color = Lerp(color, {255, 240, 130}, 0.85f);
      emit = std::max(emit, 0.5f);
    }
    if (q != Charge::kNone && palette.powered_glow[c.material] > 0.0f) {
      const float lit = palette.powered_glow[c.material];
      color = Lerp(color, {255, 236, 170}, lit);
      emit = std::max(emit, lit);
    }
  }
  // Hot particles glow by their temperature, whatever they are.
  if (kind != Kind::kFire) {
    const auto [light_color, amount] = Incandescence(celsius);
    if (amount > 0.0f) {
      color = Lerp(color, light_color, amount);
      emit = std::max(emit, 0.5f * amount);
    }
  }
  // Gases are thin: drawn half over what is behind them.
  if (kind == Kind::kGas) color = Lerp(sky, color, 0.55f);
  return {color, emit};
}

/// One row of the world as it looks. Most cells are the sky or a plain particle below the heat
/// at which things glow: one look-up each; the others are worked out by Lit.
void DrawRow(const Frame& f, int y, uint8_t* out, LitBlocks& lit) {
  const int w = f.world.Width(), h = f.world.Height();
  // Background: a faint vertical gradient, darker towards the floor.
  const float fy = static_cast<float>(y) / static_cast<float>(std::max(1, h - 1));
  const Rgb sky = Lerp({20, 22, 32}, {8, 9, 13}, fy);
  const uint32_t sky_pixel = Pixel(sky);
  // Locals, not the frame's members: a store to the picture's bytes may alias any of those, so
  // the compiler would load them again for every cell.
  const Cell* row = f.cells.Row(y).data();
  const float* temps = f.temps.Row(y).data();
  const uint8_t* plains = f.palette.plain.data();
  const std::array<uint32_t, kShades>* pixels = f.palette.pixels.data();
  for (int x = 0; x < w; ++x) {
    const Cell c = row[x];
    uint32_t pixel = sky_pixel;
    if (c.material != 0) {
      const uint8_t plain = plains[c.material];
      if (plain != 0 && !c.Burning() && temps[x] < kGlowsAt &&
          (plain == Palette::kPlain || f.Uncharged(x, y))) {
        pixel = pixels[c.material][static_cast<size_t>(c.shade >> 4)];
      } else {
        const auto [color, emit] = Lit(f, c, x, y, sky, temps[x]);
        if (emit > 0.0f && f.glow) f.glow->Add(x, y, color, emit, lit);
        pixel = Pixel(color);
      }
    }
    std::memcpy(out + static_cast<size_t>(x) * 4, &pixel, sizeof pixel);
  }
}

}  // namespace

void Render(const World& world, std::span<uint8_t> rgba, const RenderOptions& options) {
  const int w = world.Width(), h = world.Height();
  if (rgba.size() < static_cast<size_t>(w) * h * 4) return;
  if (options.view == View::kHeat) {
    RenderHeat(world, rgba);
    return;
  }
  if (options.view == View::kAir) {
    RenderAir(world, rgba, options);
    return;
  }
  const Palette& palette = PaletteOf(world.MaterialsPtr());
  if (options.view == View::kElectric) {
    RenderElectric(world, palette, rgba);
    return;
  }
  std::optional<Glow> glow;
  if (options.glow) glow.emplace(world, options.threads, w, h);
  const Frame frame(world, palette, glow ? &*glow : nullptr);
  // Bands of whole block rows: no two bands add light to one block.
  std::mutex lit_mutex;
  InBands(world, options.threads, h, kGlowScale, [&](int y0, int y1) {
    LitBlocks lit;
    for (int y = y0; y < y1; ++y) DrawRow(frame, y, &rgba[static_cast<size_t>(y) * w * 4], lit);
    if (!glow) return;
    const std::lock_guard<std::mutex> hold(lit_mutex);
    glow->Lit(lit);
  });
  if (!glow || glow->Empty()) return;
  glow->Blur();
  glow->AddTo(rgba);
}

}  // namespace sandfall::render
