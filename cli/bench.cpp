// `sandfall bench`: times a whole scene and counts its particle updates; on request, times the
// seed's naive algorithm on the same start as a historical reference, with no ratio.
#include <sys/resource.h>
#include <algorithm>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>

#include "commands.h"
#include "sandfall/app.h"
#include "sandfall/io.h"
#include "scenes.h"

namespace sandfall::cli {

void AddBench(CLI::App& app, BenchOptions& o) {
  std::string names;
  for (const bench::SceneInfo& s : bench::StandardScenes())
    names += "\n    " + s.name + ": " + s.description + " (" + std::to_string(s.width) + "x" +
             std::to_string(s.height) + ")";
  CLI::App* cmd = app.add_subcommand(
      "bench",
      "Time a scene: steps per second, ms per step, and particle updates per second (the moving "
      "particles of the chunks each step changed, summed over the steps timed). Scenes:" +
          names);
  cmd->add_option("--scene", o.scene, "a standard scene's name, or a scene PNG");
  cmd->add_option("--size", o.size, "world size WxH for a standard scene");
  cmd->add_option("--in", o.in,
                  "put the scene, walled in, in the corner of an otherwise empty world WxH");
  cmd->add_option("--steps", o.steps, "steps to time")->transform(Decimal(1, 10000000));
  cmd->add_option("--threads", o.threads, "threads, 0 = one per core")->transform(Decimal(0, 64));
  cmd->add_option("--warmup", o.warmup, "steps to run before timing (default: the scene's own)")
      ->transform(Decimal(0, 10000000));
  cmd->add_option("--seed", o.seed, "random seed")->transform(Decimal(0, UINT64_MAX));
  cmd->add_option("--materials", o.materials, "materials file instead of the built-in one");
  cmd->add_flag("--json", o.json, "print one JSON object");
  cmd->add_flag("--seed-reference", o.seed_reference,
                "also time the seed's naive algorithm on the same start, as a historical "
                "reference: no ratio, for its bug settles a world in its first step");
  cmd->add_flag("--no-fast-paths", o.no_fast_paths,
                "update every particle through its rule: what the row loops' fast paths save");
  cmd->add_flag("--no-bodies", o.no_bodies, "no rigid bodies: what they cost");
  cmd->add_flag("--bodies", o.bodies)->group("");  // the default; kept for older scripts
  cmd->add_option("--app", o.app_frames,
                  "instead: open the game window on the scene and time the parts of N frames")
      ->expected(0, 1)
      ->default_str("600")
      ->transform(Decimal(1, 1000000));
}

namespace {

double Seconds(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

/// Peak resident memory of this process, bytes.
int64_t PeakRss() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<int64_t>(u.ru_maxrss) * 1024;
}

/// The world the figures start from: the scene (walled into a larger world with --in) after
/// its warm-up, whose length is stored in `warmup`.
std::unique_ptr<World> StartWorld(const BenchOptions& o, const WorldDef& def, int& warmup) {
  const bench::SceneInfo* info = bench::FindScene(o.scene);
  std::unique_ptr<World> world;
  warmup = o.warmup;
  if (info) {
    int w = info->width, h = info->height;
    if (!o.size.empty()) ParseSize(o.size, w, h);
    world = std::make_unique<World>(bench::MakeScene(info->name, w, h, def));
    if (warmup < 0) warmup = info->warmup;
  } else {
    if (!o.size.empty()) throw UsageError("--size only goes with a standard scene");
    world = std::make_unique<World>(io::LoadScene(o.scene, def));
  }
  if (!o.in.empty()) {
    int w = 0, h = 0;
    ParseSize(o.in, w, h);
    if (w < world->Width() + 1 || h < world->Height() + 1)
      throw UsageError("--in " + o.in + ": must be larger than the scene");
    WorldDef big = def;
    big.width = w, big.height = h;
    auto larger = std::make_unique<World>(big);
    for (int y = 0; y < world->Height(); ++y)
      for (int x = 0; x < world->Width(); ++x)
        if (world->At(x, y).material != 0) larger->SetCell(x, y, world->At(x, y));
    // A wall where the scene's own edges were, so the same things happen in it.
    const int wall = def.materials->Find("wall");
    for (int x = 0; x <= world->Width(); ++x) larger->Set(x, world->Height(), wall);
    for (int y = 0; y <= world->Height(); ++y) larger->Set(world->Width(), y, wall);
    world = std::move(larger);
  }
  warmup = std::max(warmup, 0);
  world->Step(warmup);
  return world;
}

/// The steps timed, in a function of their own so that a profiler can count them alone
/// (callgrind's --toggle-collect='*TimedSteps*': not the scene's making, its warm-up or the
/// counted run).
[[gnu::noinline]] void TimedSteps(World& world, int steps, int64_t& awake, int64_t& visited) {
  for (int i = 0; i < steps; ++i) {
    world.Step();
    awake += world.LastStepStats().chunks_awake;
    visited += world.LastStepStats().cells_visited;
  }
}

}  // namespace

int Bench(const BenchOptions& o) {
  WorldDef def = DefaultWorldDef();
  def.seed = o.seed;
  def.threads = o.threads;
  def.fast_paths = !o.no_fast_paths;
  def.bodies = BodiesFlag("bench", o.bodies, o.no_bodies, true);
  def.materials = o.materials.empty() ? io::DefaultMaterials() : io::LoadMaterials(o.materials);
  int warmup = 0;
  std::unique_ptr<World> world = StartWorld(o, def, warmup);
  if (o.app_frames > 0) {
    app::PlayOptions p;
    p.threads = o.threads;
    p.measure_frames = o.app_frames;
    p.materials = o.materials;
    return app::Play(p, std::move(world));
  }

  int64_t awake = 0, visited = 0;
  const auto t0 = std::chrono::steady_clock::now();
  TimedSteps(*world, o.steps, awake, visited);
  const double seconds = Seconds(std::chrono::steady_clock::now() - t0);
  const int64_t peak_rss = PeakRss();  // before anything but the timed world is made
  const int threads =
      def.threads > 0 ? def.threads : static_cast<int>(std::thread::hardware_concurrency());

  // Counting reads every cell after each step, so it is done apart from the timing: the same
  // steps from the same start once more. The step is deterministic: it ends in the same world.
  std::unique_ptr<World> counted = StartWorld(o, def, warmup);
  std::unique_ptr<bench::NaiveWorld> naive;
  if (o.seed_reference) naive = std::make_unique<bench::NaiveWorld>(*counted);
  const bench::ParticleUpdates count = bench::StepCounted(*counted, o.steps);
  if (counted->Hash() != world->Hash())
    throw std::runtime_error("bench: the steps counted ended in another world (hash " +
                             io::HashHex(counted->Hash()) + ") than the steps timed (" +
                             io::HashHex(world->Hash()) + ")");
  counted.reset();

  double seed_seconds = 0;
  if (naive) {
    const auto t1 = std::chrono::steady_clock::now();
    for (int i = 0; i < o.steps; ++i) naive->Step();
    seed_seconds = Seconds(std::chrono::steady_clock::now() - t1);
  }
  const double cells = static_cast<double>(world->Width()) * world->Height();
  const double updates_per_s = static_cast<double>(count.updates) / seconds;

  nlohmann::ordered_json j;
  j["scene"] = o.scene;
  j["width"] = world->Width();
  j["height"] = world->Height();
  j["steps"] = o.steps;
  j["warmup"] = warmup;
  j["threads"] = threads;
  j["seconds"] = seconds;
  j["particles"] = count.particles;
  j["particle_updates"] = count.updates;
  j["particle_updates_per_s"] = updates_per_s;
  j["steps_per_s"] = o.steps / seconds;
  j["ms_per_step"] = 1000.0 * seconds / o.steps;
  j["chunks_awake_per_step"] = static_cast<double>(awake) / o.steps;
  j["cells_visited_per_step"] = static_cast<double>(visited) / o.steps;
  j["hash"] = io::HashHex(world->Hash());
  {
    const std::vector<BodyInfo> bodies = world->Bodies();
    j["bodies"] = bodies.size();
    j["bodies_awake"] =
        std::count_if(bodies.begin(), bodies.end(), [](const BodyInfo& b) { return b.awake; });
  }
  j["world_bytes_per_cell"] = static_cast<double>(world->MemoryBytes()) / cells;
  j["peak_rss_bytes_per_cell"] = static_cast<double>(peak_rss) / cells;
  if (naive) {
    nlohmann::ordered_json r;
    r["seconds"] = seed_seconds;
    r["steps_per_s"] = o.steps / seed_seconds;
    r["ms_per_step"] = 1000.0 * seed_seconds / o.steps;
    j["seed_reference"] = r;
  }
  if (o.json) {
    std::cout << j.dump() << "\n";
    return 0;
  }
  std::printf("%s %dx%d, %d steps after %d of warm-up, %d thread%s\n", o.scene.c_str(),
              world->Width(), world->Height(), o.steps, warmup, threads, threads == 1 ? "" : "s");
  std::printf("  sandfall: %.3f s, %.1f steps/s, %.3f ms/step, %.1f M particle updates/s\n",
              seconds, o.steps / seconds, 1000.0 * seconds / o.steps, updates_per_s / 1e6);
  std::printf(
      "  particle updates: %lld in %d steps, of %.0f moving particles on average "
      "(those asleep not counted)\n",
      static_cast<long long>(count.updates), o.steps, count.particles);
  if (naive)
    std::printf(
        "  seed's naive algorithm, a historical reference and no peer (its bug settles a world "
        "in its first step): %.3f s, %.1f steps/s, %.3f ms/step\n",
        seed_seconds, o.steps / seed_seconds, 1000.0 * seed_seconds / o.steps);
  return 0;
}

}  // namespace sandfall::cli
