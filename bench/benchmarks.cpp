// Google Benchmark timings: a step of each standard scene against the seed's naive step on the
// same scene, and the renderer. One iteration is one step (or one frame); the world keeps
// evolving across iterations, as it would in the game.
#include <benchmark/benchmark.h>

#include <memory>

#include "sandfall/io.h"
#include "sandfall/render.h"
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
  const double particles = static_cast<double>(sandfall::bench::MovingParticles(*world));
  for (auto _ : state) world->Step();
  state.counters["particle_updates/s"] =
      benchmark::Counter(particles, benchmark::Counter::kIsIterationInvariantRate);
}

void NaiveStep(benchmark::State& state, const std::string& name) {
  auto world = Scene(name, 1);
  sandfall::bench::NaiveWorld naive(*world);
  const double particles = static_cast<double>(naive.Particles());
  for (auto _ : state) naive.Step();
  state.counters["particle_updates/s"] =
      benchmark::Counter(particles, benchmark::Counter::kIsIterationInvariantRate);
}

void Render(benchmark::State& state) {
  auto world = Scene("busy", 1);
  sandfall::io::Image image(world->Width(), world->Height());
  for (auto _ : state) sandfall::render::Render(*world, image.rgba);
  state.SetItemsProcessed(state.iterations() * world->Width() * world->Height());
}

}  // namespace

BENCHMARK_CAPTURE(Step, mix, "mix", 1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(NaiveStep, mix, "mix")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Step, sinking, "sinking", 1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(NaiveStep, sinking, "sinking")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Step, busy, "busy", 1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Step, busy_2_threads, "busy", 2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(NaiveStep, busy, "busy")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Step, settled, "settled", 1)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(NaiveStep, settled, "settled")->Unit(benchmark::kMillisecond);
BENCHMARK(Render)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
