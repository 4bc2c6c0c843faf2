// The `sandfall` subcommands and what they share: options, errors, exit codes.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace sandfall::cli {

/// Bad usage or bad input: exit 2 with one line on stderr.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Fails with a UsageError unless the folder that `path` would be written into exists.
void CheckWritable(const std::string& path);
/// Fails with an io::Error (bad input) unless `path` names a regular file that can be read.
void CheckReadable(const std::string& path);

/// A number option's rule: decimal digits only (see io::IsDecimal), from `lo` to `hi`. Use as
/// `->transform(Decimal(lo, hi))`: it also hands CLI11 the number without leading zeros, which
/// it would read as octal.
CLI::Validator Decimal(uint64_t lo, uint64_t hi);

struct RunOptions {
  std::string scene;
  std::string replay;
  int steps = -1;
  uint64_t seed = 1;
  int threads = 0;
  bool no_sleep = false;
  bool no_fast_paths = false;
  bool no_bodies = false;
  bool bodies = false;  // accepted and ignored: bodies are on unless --no-bodies
  std::string materials;
  std::string out, out_scene, gif, save;
  std::string out_creation, title;
  std::string out_link;
  std::string view = "materials";  // or "heat", for --out
  bool drop_unknown = false;
  int every = 4;
  bool stats = false;
};
void AddRun(CLI::App& app, RunOptions& o);
int Run(const RunOptions& o);

struct BenchOptions {
  std::string scene = "mix";
  std::string size;
  std::string in;
  int steps = 1000;
  int threads = 0;
  int warmup = -1;
  uint64_t seed = 1;
  bool json = false;
  bool seed_reference = false;
  bool no_fast_paths = false;
  bool no_bodies = false;
  bool bodies = false;  // accepted and ignored: bodies are on unless --no-bodies
  int app_frames = 0;
  std::string materials;
};
void AddBench(CLI::App& app, BenchOptions& o);
int Bench(const BenchOptions& o);

struct PlayCliOptions {
  std::string scene, size, materials, replay, record;
  uint64_t seed = 1;
  int threads = 0;
  int rate = -1;  // not given: the player's setting
  bool stats = false, quit_at_end = false, mute = false;
  bool bodies = false, no_bodies = false;  // neither: the engine's default
};
void AddPlay(CLI::App& app, PlayCliOptions& o);
int Play(const PlayCliOptions& o);

/// Whether the world has rigid bodies, from `--bodies` and `--no-bodies` (neither: `otherwise`);
/// throws UsageError if both are given, naming `command`.
bool BodiesFlag(const char* command, bool bodies, bool no_bodies, bool otherwise);

/// Parses "WxH" into a size of 1..8192 each way; throws UsageError.
void ParseSize(const std::string& text, int& width, int& height);

struct GalleryOptions {
  std::string dir, out;
  std::string page = "../index.html";
  std::string base;  // "": OUT's own name
  int thumb = 160;
};
void AddGallery(CLI::App& app, GalleryOptions& o);
int Gallery(const GalleryOptions& o);

struct MaterialsOptions {
  bool keys = false;
  bool json = false;
  std::string materials;
};
void AddMaterials(CLI::App& app, MaterialsOptions& o);
int Materials(const MaterialsOptions& o);

}  // namespace sandfall::cli
