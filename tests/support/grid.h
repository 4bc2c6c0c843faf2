// Test support: worlds written as small text grids, one character per cell.
//   .  empty    #  wall     s  sand     r  stone    w  water    o  oil
//   c  cement   C  concrete W  wood     f  fire     k  smoke    v  steam
#pragma once

#include <string>
#include <vector>

#include "sandfall/engine.h"

namespace sandfall::test {

/// The built-in material table.
std::shared_ptr<const MaterialTable> Materials();
/// Material id by name; fails the test if there is none.
int Id(const std::string& name);

/// A world made from rows of text (all the same length).
World FromGrid(const std::vector<std::string>& rows, uint64_t seed = 1, bool sleep = true,
               int threads = 1);
/// The world as rows of text, in the same alphabet.
std::vector<std::string> ToGrid(const World& world);
/// An empty world of the given size.
World Empty(int w, int h, uint64_t seed = 1, bool sleep = true, int threads = 1);
/// The same with rigid bodies on (WorldDef::bodies, the default, said outright).
World EmptyWithBodies(int w, int h);
/// Fills a rectangle (inclusive) with a material.
void Fill(World& world, int x0, int y0, int x1, int y1, const std::string& material);
/// Walls along all four sides, one cell thick.
void Walls(World& world);
/// Number of cells of a material.
int64_t Count(const World& world, const std::string& material);
/// Cells of the world that are burning.
int64_t Burning(const World& world);
/// Joined with newlines, for readable failure messages.
std::string Show(const std::vector<std::string>& rows);

}  // namespace sandfall::test
