// The rigid bodies where there is no Box2D (the web build): none are made, and rigid solids stay
// where they are, as any static cell.
#include "world_impl.h"

namespace sandfall {
namespace detail {
struct BodyWorld {};
}  // namespace detail

void World::Impl::BodiesDeleter::operator()(detail::BodyWorld* b) const {
  delete b;
}

void World::Impl::StepBodies() {
  for (auto& l : lost) l.clear();
  lost_outside.clear();
  painted_bodies.clear();
}

std::vector<BodyInfo> World::Impl::BodyList() const {
  return {};
}

void World::Impl::RestoreBodies(std::span<const BodyInfo>) {}

}  // namespace sandfall
