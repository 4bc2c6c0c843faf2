// Google Benchmark timings: a step of each standard scene, the renderer, saving and loading. One
// iteration is one step (or one frame); the world keeps evolving across iterations, as it would
// in the game, for as many as the library chooses: so these give time per step only. Particle
// updates per second, over a fixed number of steps from the start, are `sandfall bench`'s.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <vector>

#include "sandfall/io.h"
#include "sandfall/render.h"
#include "sandfall/save.h"
#include "scenes.h"

namespace {

using sandfall::World;

std::unique_ptr<World> Scene(const std::string& name, int threads) {
  const sandfall::bench::SceneInfo* info = sandfall::bench::FindScene(name);
  sandfall::WorldDef def = sandfall::DefaultWorldDef();
  def.threads = threads;
  def.materials = sandfall::io::DefaultMaterials();
  auto world =
      std::make_unique<World>(sandfall::bench::MakeScene(name, info->width, info->height, def));
  world->Step(info->warmup);
  return world;
}

void Step(benchmark::State& state, const std::string& name, int threads) {
  auto world = Scene(name, threads);
  for (auto _ : state) world->Step();
}

/// The seed's naive step, a historical reference and no peer: its bug settles the world in the
/// first iteration, and every later one scans a world at rest.
void SeedReferenceStep(benchmark::State& state, const std::string& name) {
  auto world = Scene(name, 1);
  sandfall::bench::NaiveWorld naive(*world);
  for (auto _ : state) naive.Step();
}

/// Draws `world`, which holds still, at every iteration: the same frame each time. With
/// SANDFALL_BENCH_PNG set, the frame is written there, to be looked at.
void DrawStill(benchmark::State& state, const World& world) {
  sandfall::io::Image image(world.Width(), world.Height());
  for (auto _ : state) sandfall::render::Render(world, image.rgba);
  if (const char* path = std::getenv("SANDFALL_BENCH_PNG")) sandfall::io::WritePng(path, image);
  state.SetItemsProcessed(state.iterations() * world.Width() * world.Height());
}

void Render(benchmark::State& state) {
  DrawStill(state, *Scene("busy", 1));
}

/// The demo scene as a newcomer first sees it burn: after 300 steps its fire is lit and glows.
void RenderDemo(benchmark::State& state) {
  sandfall::WorldDef def = sandfall::DefaultWorldDef();
  def.materials = sandfall::io::DefaultMaterials();
  World world = sandfall::bench::MakeScene("demo", 600, 600, def);
  world.Step(300);
  DrawStill(state, world);
}

/// A world lit across its lower half: a lake of lava under a wood of trunks it sets alight, after
/// 120 steps (flames, smoke, glowing lava and burning wood).
World Ablaze() {
  sandfall::WorldDef def = sandfall::DefaultWorldDef();
  def.materials = sandfall::io::DefaultMaterials();
  World world(def);
  const sandfall::MaterialTable& m = world.Materials();
  sandfall::Brush brush;
  world.PaintRect(0, 420, 599, 599, m.Find("lava"), brush);
  for (int x = 4; x < 600; x += 12) world.PaintRect(x, 150, x + 5, 419, m.Find("wood"), brush);
  world.Step(120);
  return world;
}

void RenderAblaze(benchmark::State& state) {
  DrawStill(state, Ablaze());
}

/// A busy world of 1920x1080, a full-HD window's worth of cells.
void RenderBusyFullHd(benchmark::State& state) {
  const sandfall::bench::SceneInfo* info = sandfall::bench::FindScene("busy");
  sandfall::WorldDef def = sandfall::DefaultWorldDef();
  def.materials = sandfall::io::DefaultMaterials();
  World world = sandfall::bench::MakeScene("busy", 1920, 1080, def);
  world.Step(info->warmup);
  DrawStill(state, world);
}

/// Two worlds of two tables drawn in turn, as two views of a program are: each keeps its palette.
void RenderTwoInTurn(benchmark::State& state) {
  auto world = Scene("busy", 1);
  sandfall::WorldDef def = sandfall::DefaultWorldDef();
  const auto builtin = sandfall::io::DefaultMaterials();
  def.materials = std::make_shared<const sandfall::MaterialTable>(
      std::vector<sandfall::MaterialDef>(builtin->Defs().begin(), builtin->Defs().end()),
      std::vector<sandfall::ReactionDef>(builtin->Reactions().begin(), builtin->Reactions().end()));
  def.width = world->Width(), def.height = world->Height();
  World other(def);
  sandfall::io::Image image(world->Width(), world->Height());
  for (auto _ : state) {
    sandfall::render::Render(*world, image.rgba);
    sandfall::render::Render(other, image.rgba);
  }
  state.SetItemsProcessed(state.iterations() * 2 * world->Width() * world->Height());
}

/// A full world: every cell a particle of one of the non-empty materials, at random, which is
/// the hardest case for the compressor. Its side is the benchmark's argument.
std::unique_ptr<World> FullWorld(int side) {
  sandfall::WorldDef def = sandfall::DefaultWorldDef();
  def.width = def.height = side;
  def.materials = sandfall::io::DefaultMaterials();
  auto world = std::make_unique<World>(def);
  uint64_t x = 0x9e3779b97f4a7c15ULL;
  const int kinds = world->Materials().Size() - 1;
  for (int cy = 0; cy < side; ++cy)
    for (int cx = 0; cx < side; ++cx) {
      x ^= x << 13, x ^= x >> 7, x ^= x << 17;
      world->Set(cx, cy, 1 + static_cast<int>(x % static_cast<uint64_t>(kinds)));
    }
  return world;
}

std::string SavePath(int side) {
  return (std::filesystem::temp_directory_path() /
          ("sandfall_bench_" + std::to_string(side) + ".sand"))
      .string();
}

/// Saving to disk as the game does: encode, write a temporary file, flush it, rename it.
void Save(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));
  auto world = FullWorld(side);
  const std::string path = SavePath(side);
  for (auto _ : state) sandfall::io::SaveWorld(path, *world);
  state.counters["file_bytes"] = static_cast<double>(std::filesystem::file_size(path));
  state.counters["cells"] = static_cast<double>(side) * side;
  std::filesystem::remove(path);
}

/// Loading from disk: read, check everything, decompress, build the world.
void Load(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));
  const std::string path = SavePath(side);
  sandfall::io::SaveWorld(path, *FullWorld(side));
  sandfall::WorldDef def = sandfall::DefaultWorldDef();
  def.materials = sandfall::io::DefaultMaterials();
  for (auto _ : state) benchmark::DoNotOptimize(sandfall::io::LoadWorld(path, def).Hash());
  state.counters["file_bytes"] = static_cast<double>(std::filesystem::file_size(path));
  std::filesystem::remove(path);
}

}  // namespace

BENCHMARK_CAPTURE(Step, mix, "mix", 1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Step, sinking, "sinking", 1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Step, busy, "busy", 1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Step, busy_2_threads, "busy", 2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Step, settled, "settled", 1)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Step, demo, "demo", 1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Step, demo_2_threads, "demo", 2)->Unit(benchmark::kMillisecond);
BENCHMARK(Render)->Unit(benchmark::kMillisecond);
BENCHMARK(RenderDemo)->Unit(benchmark::kMillisecond);
BENCHMARK(RenderAblaze)->Unit(benchmark::kMillisecond);
BENCHMARK(RenderBusyFullHd)->Unit(benchmark::kMillisecond);
BENCHMARK(RenderTwoInTurn)->Unit(benchmark::kMillisecond);
BENCHMARK(Save)->Arg(600)->Arg(4096)->Unit(benchmark::kMillisecond);
BENCHMARK(Load)->Arg(600)->Arg(4096)->Unit(benchmark::kMillisecond);
// Last and apart: the seed's step is a historical reference, not a figure to set beside Step's.
BENCHMARK_CAPTURE(SeedReferenceStep, mix, "mix")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(SeedReferenceStep, sinking, "sinking")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(SeedReferenceStep, busy, "busy")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(SeedReferenceStep, settled, "settled")->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
