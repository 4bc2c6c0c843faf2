// The rigid bodies as one of the world's systems: what the cells' step and painting tell them
// (the rigid cells that ended, the body brush's stroke), the body system of bodies.h (made at the
// first loose piece), and what the body brush painted that could not become bodies.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "sandfall/engine.h"

namespace sandfall::detail {

class BodySystem;
class BodyHost;

class WorldBodies {
 public:
  /// Makes what the bodies see of the world: called when the first body is made.
  using MakeHost = std::function<std::unique_ptr<BodyHost>()>;

  WorldBodies();
  ~WorldBodies();
  WorldBodies(const WorldBodies&) = delete;
  WorldBodies& operator=(const WorldBodies&) = delete;

  /// A list of lost cells for each of `stripes` stripes.
  void Resize(size_t stripes) { lost_.resize(stripes); }
  /// Where stripe `j`'s step notes the rigid cells it ends (StepContext::lost).
  std::vector<std::ptrdiff_t>* LostIn(size_t j) { return &lost_[j]; }
  /// A rigid or anchored cell at grid index `i` ended from outside the step: the bodies look at
  /// what it held up.
  void LostOutside(std::ptrdiff_t i) { lost_outside_.push_back(i); }
  /// Cell `i` was painted with the body brush since the last step (one stroke), to become part
  /// of a body; past kMaxBodies bodies of kMaxBodyCells cells only that there was more is kept,
  /// and the whole stroke stays static. So a stroke over the whole world lists few cells.
  void Painted(std::ptrdiff_t i);
  /// Pieces the body brush painted that the last Before left static (StepStats::bodies_refused).
  int Refused() const { return refused_; }

  /// The bodies' step, before the cells' step: with what was lost and painted since the last,
  /// the bodies made if there is anything for them to do. Returns whether Box2D steps; then
  /// Physics runs beside the cells' step, and After, with what that step lost, after it.
  bool Before(const MakeHost& host);
  void Physics();
  void After();

  /// Drops every body (a snapshot replaced the cells): their cells stay, as static cells.
  void Forget();
  /// The bodies as World::Bodies gives them.
  std::vector<BodyInfo> List() const;
  /// The bodies of `list` in place of any there are (World::RestoreBodies); throws
  /// std::invalid_argument, naming the body and the cell, for a list the grid cannot hold.
  void Restore(std::span<const BodyInfo> list, const MakeHost& host);

 private:
  void ForgetPainted() {
    painted_.clear();
    painted_too_big_ = false;
  }
  std::vector<std::vector<std::ptrdiff_t>> lost_;  // by stripe
  std::vector<std::ptrdiff_t> lost_outside_;       // by grid index
  std::vector<std::ptrdiff_t> painted_;
  bool painted_too_big_ = false;
  int refused_ = 0;
  std::unique_ptr<BodySystem> system_;
};

}  // namespace sandfall::detail
