// sandfall render: a world drawn as RGBA pixels, the same for the window and the command line.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <utility>

#include "sandfall/engine.h"

namespace sandfall::render {

/// What a picture shows.
enum class View {
  kMaterials,  ///< the world as it looks: colours, flames, glow and incandescence
  kHeat,       ///< every cell's temperature as a colour (HeatColor); its legend: RenderLegend
  kAir,        ///< the air over the dimmed world: pressure as colour (AirColor), wind as lines
  /// Electricity: the world dimmed, what conducts drawn plain, pulses bright yellow and the
  /// cells resting after one blue (docs/electricity.md)
  kElectric,
};

struct RenderOptions {
  bool glow = true;  ///< light from fire and burning cells spills onto their surroundings
  View view = View::kMaterials;
  /// Drawn on the world's threads (World::RunOnThreads), in bands of rows: the same picture.
  /// The world must not step meanwhile.
  bool threads = true;
};

/// One stop of the heat view's colour map: a temperature and its colour (0xRRGGBB).
struct HeatStop {
  float celsius;
  uint32_t rgb;
  const char* name;  ///< what the colour is called, for the player
};
/// The heat view's stops, coldest first; colours between them are blended.
std::span<const HeatStop> HeatLegend();
/// The stops in words, for help and messages: "blue -60 C, cyan 0 C, ..., white 1500 C".
std::string HeatLegendText();
/// The heat view's colour for a temperature.
uint32_t HeatColor(float celsius);

/// Pressure at which the air view's colour is full: air units (a blast makes tens).
inline constexpr float kAirViewFull = 20.0f;
/// The air view's colour for a pressure, 0xRRGGBB, and how much of it covers the world (0..1):
/// red-orange above the open air's, blue below, none at 0, full at +-kAirViewFull.
std::pair<uint32_t, float> AirColor(float pressure);

/// Rows of a view's legend strip: labels above a colour bar.
inline constexpr int kLegendRows = 13;
/// Whether a view has a legend (the heat and air views do).
bool HasLegend(View view);
/// A view's legend, drawn beside the world, never over it: a strip `width` pixels wide and
/// kLegendRows tall into `rgba` (width * kLegendRows * 4 bytes; black for a view without one).
void RenderLegend(View view, int width, std::span<uint8_t> rgba);

/// Draws `world` into `rgba`: width * height * 4 bytes, row by row from the top. Each particle
/// gets its material's colour varied by its shade; fire flickers with the step.
void Render(const World& world, std::span<uint8_t> rgba, const RenderOptions& options = {});

}  // namespace sandfall::render
