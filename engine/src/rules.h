// The rules the step applies to a cell, one file per family (powders, liquids, gases, fire, heat,
// reactions), declared against the step's context.
#pragma once

#include "step.h"

namespace sandfall::detail {

// Rules, one file per family. Each updates the particle at (x, y), which has not moved yet
// this step.
void UpdatePowder(StepContext& c, int x, int y);
void UpdateLiquid(StepContext& c, int x, int y);
void UpdateGas(StepContext& c, int x, int y);
void UpdateFire(StepContext& c, int x, int y);

/// Sets the particle at (x, y) burning (fire.cpp).
void Kindle(StepContext& c, int x, int y);
/// Whether the cell at (x, y) has air to burn with: an empty cell, a gas or a flame beside it.
bool HasAir(StepContext& c, int x, int y);
/// Heat, for the cell at (x, y), empty or not: exchanges heat with the cells to its right and
/// below, and applies what their temperatures do to them (heat.cpp).
void UpdateHeat(StepContext& c, int x, int y);
/// The effects of (x, y)'s temperature: a phase change, catching fire. True if replaced.
bool HeatRules(StepContext& c, int x, int y);
/// The blast of an exploding particle at (x, y).
void Explode(StepContext& c, int x, int y);
/// Burning, ignition and reactions, for any cell; returns true if the cell was replaced.
bool UpdateBurning(StepContext& c, int x, int y);
bool UpdateReactions(StepContext& c, int x, int y);
/// The at-rest reactions of a powder at (x, y) that cannot move this step; true if replaced.
bool AtRest(StepContext& c, int x, int y);

/// Ages a gas or fire particle; returns true if it reached the end of its life and was replaced.
bool AgeAndExpire(StepContext& c, int x, int y);
/// Rises (or sinks) one cell by buoyancy with a random sideways flicker; true if it moved.
bool Buoyant(StepContext& c, int x, int y);

}  // namespace sandfall::detail
