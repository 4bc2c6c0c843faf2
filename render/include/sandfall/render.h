// sandfall render: a world drawn as RGBA pixels, the same for the window and the command line.
#pragma once

#include <cstdint>
#include <span>

#include "sandfall/engine.h"

namespace sandfall::render {

struct RenderOptions {
  bool glow = true;  ///< light from fire and burning cells spills onto their surroundings
};

/// Draws `world` into `rgba`: width * height * 4 bytes, row by row from the top. Each particle
/// gets its material's colour varied by its shade; fire flickers with the step.
void Render(const World& world, std::span<uint8_t> rgba, const RenderOptions& options = {});

}  // namespace sandfall::render
