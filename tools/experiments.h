// The catalogue of classic experiments (docs/experiments.md): what a player builds first to see
// fire, water, heat and steam meet. Each one is a replay made in code for any size, depth and
// seed, so a test can run the same experiment more than one way; make_experiments writes each at
// its usual size to scenes/experiments/, and scripts/experiments-sheet.sh draws them all.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "sandfall/engine.h"
#include "sandfall/replay.h"

namespace sandfall::experiments {

/// How an experiment is built: its world's size (cells), the depth of its main part (the pond, the
/// cover over a charge, the flood; cells) and its seed. Zero means the experiment's usual value.
struct Setup {
  int width = 0, height = 0;
  int depth = 0;
  uint64_t seed = 1;
};

/// One experiment of the catalogue.
struct Experiment {
  std::string_view name;     ///< its file's name in scenes/experiments/, without ".replay"
  std::string_view title;    ///< a few words, for the contact sheet
  std::string_view expect;   ///< what a player should see, one sentence
  int width, height, depth;  ///< its usual size and depth, cells
  io::Replay (*build)(const Setup& setup);
};

/// Every experiment, in the order the contact sheet shows them.
std::span<const Experiment> Catalogue();
/// The experiment called `name`; throws std::invalid_argument if there is none.
const Experiment& Find(std::string_view name);
/// `setup` with its zeros filled in from the experiment's usual values.
Setup Filled(const Experiment& experiment, Setup setup);
/// The experiment's replay, built with `setup` (its zeros filled in).
io::Replay Build(const Experiment& experiment, Setup setup = {});

/// An experiment playing: its world, stepped with the replay's events done at their steps.
class Lab {
 public:
  /// The experiment `name` built with `setup`. A scene it begins from is looked for in `folder`
  /// (the repository's scenes/experiments/ by default).
  explicit Lab(std::string_view name, Setup setup = {}, const std::string& folder = "");
  /// Steps on until the world has taken `step` steps (60 steps are a second).
  void To(uint64_t step);
  /// Steps on until `seconds` of game time have passed since the start.
  void Seconds(double seconds) { To(static_cast<uint64_t>(seconds * 60.0 + 0.5)); }
  /// How it was built, its zeros filled in.
  const Setup& setup() const { return setup_; }

 private:
  Lab(const Experiment& experiment, Setup setup, const std::string& folder);
  Setup setup_;

 public:
  World world;

 private:
  io::History history_;
  io::ReplayPlayer player_;
};

}  // namespace sandfall::experiments
