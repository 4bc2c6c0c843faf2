// The world's side of the rigid bodies: detail::WorldBodies (world_bodies.h), what the bodies
// see of World::Impl (BodiesHost), and the changes to the cells they ask of it.
#include "world_bodies.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "bodies.h"
#include "world_impl.h"

namespace sandfall {
namespace detail {

WorldBodies::WorldBodies() = default;
WorldBodies::~WorldBodies() = default;

void WorldBodies::Painted(std::ptrdiff_t i) {
  if (painted_too_big_) return;
  painted_too_big_ = painted_.size() >= size_t{kMaxBodies} * kMaxBodyCells;
  if (painted_too_big_)
    painted_ = {};
  else
    painted_.push_back(i);
}

bool WorldBodies::Before(const MakeHost& host) {
  std::vector<std::ptrdiff_t> gone;
  for (auto& l : lost_) {
    gone.insert(gone.end(), l.begin(), l.end());
    l.clear();
  }
  gone.insert(gone.end(), lost_outside_.begin(), lost_outside_.end());
  lost_outside_.clear();
  // Stripes run on any thread in any order: sorted, the list is the same whatever ran where.
  std::sort(gone.begin(), gone.end());
  gone.erase(std::unique(gone.begin(), gone.end()), gone.end());
  std::vector<std::ptrdiff_t> painted = std::move(painted_);
  const bool too_big = painted_too_big_;
  ForgetPainted();
  refused_ = too_big ? 1 : 0;
  std::sort(painted.begin(), painted.end());
  painted.erase(std::unique(painted.begin(), painted.end()), painted.end());
  if (!system_ && gone.empty() && painted.empty()) return false;
  if (!system_) system_ = std::make_unique<BodySystem>(host());
  int refused = 0;
  const bool stepping = system_->Before(gone, painted, refused);
  refused_ += refused;
  return stepping;
}

void WorldBodies::Physics() {
  system_->Physics();
}

void WorldBodies::After() {
  system_->After(lost_);
}

void WorldBodies::Forget() {
  system_.reset();
  for (auto& l : lost_) l.clear();
  lost_outside_.clear();
  ForgetPainted();
}

std::vector<BodyInfo> WorldBodies::List() const {
  if (!system_) return {};
  return system_->List();
}

namespace {

/// Throws std::invalid_argument, naming it, if body `n` of a list cannot be in this grid: no
/// cells, a position or velocity that is not a number or too far out, a cell outside the world,
/// with a place in the body out of range, not rigid, or already claimed (in `claimed`, by grid
/// index, the body each cell is in, from 1).
void CheckBody(const BodyInfo& body, size_t n, const Grid& grid, const Tables& t,
               std::vector<uint32_t>& claimed) {
  const std::string which = "body " + std::to_string(n);
  if (body.cells.empty()) throw std::invalid_argument(which + " has no cells");
  if (!std::isfinite(body.x) || !std::isfinite(body.y) || !std::isfinite(body.angle) ||
      !std::isfinite(body.vx) || !std::isfinite(body.vy) || !std::isfinite(body.spin))
    throw std::invalid_argument(which + " has a position or velocity that is not a number");
  // Its origin is within reach of its cells (each less than kMaxWorldSide along each axis from
  // it), so within that of the world: far from overflowing where its cells are placed.
  const float reach = 2.0f * kMaxWorldSide;
  if (!(body.x >= -reach && body.x <= static_cast<float>(grid.w) + reach && body.y >= -reach &&
        body.y <= static_cast<float>(grid.h) + reach))
    throw std::invalid_argument(which + "'s position (" + std::to_string(body.x) + ", " +
                                std::to_string(body.y) + ") is too far outside the world");
  for (const BodyCell& c : body.cells) {
    const std::string cell =
        which + "'s cell (" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
    if (c.x < 0 || c.y < 0 || c.x >= grid.w || c.y >= grid.h)
      throw std::invalid_argument(cell + " is outside the world");
    if (c.local_x < 0 || c.local_y < 0 || c.local_x >= kMaxWorldSide || c.local_y >= kMaxWorldSide)
      throw std::invalid_argument(cell + " has a place in the body out of range");
    if (!t.props[grid.At(c.x, c.y).material].rigid)
      throw std::invalid_argument(cell + " is not of a rigid material");
    uint32_t& o = claimed[static_cast<size_t>(grid.Index(c.x, c.y))];
    if (o != 0) throw std::invalid_argument(cell + " is in a body twice, or in two");
    o = static_cast<uint32_t>(n + 1);
  }
}

}  // namespace

void WorldBodies::Restore(std::span<const BodyInfo> list, const MakeHost& host) {
  Forget();
  if (list.empty()) return;
  std::unique_ptr<BodyHost> seen = host();
  const Grid& grid = seen->grid();
  std::vector<uint32_t> claimed(BodySystem::OwnerSize(grid), 0);
  for (size_t n = 0; n < list.size(); ++n) CheckBody(list[n], n, grid, seen->tables(), claimed);
  // Keys 1..n, as the bodies are made from the list.
  system_ = std::make_unique<BodySystem>(std::move(seen), std::move(claimed));
  system_->Restore(list);
}

}  // namespace detail

/// What the bodies see of the world: World::Impl's grid, tables, step and threads, and its marks.
struct World::Impl::BodiesHost final : detail::BodyHost {
  explicit BodiesHost(Impl& world) : w(world) {}
  detail::Grid& grid() override { return w.grid; }
  const detail::Tables& tables() const override { return w.tables(); }
  detail::ThreadPool& pool() override { return *w.pool; }
  uint64_t step() const override { return w.step; }
  uint64_t seed() const override { return w.def.seed; }
  void MarkCells(const detail::Rect& r) override {
    w.MarkCells(r.x0, r.y0, r.x1, r.y1, /*and_next=*/false);
  }
  // While all of the air is still, nothing it reads can matter until it stirs, so the chunks
  // are only marked for it to read once air moves near them, as where liquid moved (unless the
  // cells drive it).
  void MarkAir(const detail::Rect& r, bool drives_air) override {
    if (w.air.field.Active() || drives_air)
      w.air.Dirty(w.grid, r.x0, r.y0, r.x1, r.y1);
    else
      w.air.Stale(w.grid, r.x0, r.y0, r.x1, r.y1);
  }
  void Crumble(bodies::Point p, uint64_t salt) override { w.Crumble(p, salt); }
  void NoteLost(int x, int y, uint8_t material) override { w.NoteLost(x, y, material); }
  Impl& w;
};

detail::WorldBodies::MakeHost World::Impl::BodiesHostMaker() {
  return [this] { return std::make_unique<BodiesHost>(*this); };
}

void World::Impl::Crumble(bodies::Point p, uint64_t salt) {
  const std::ptrdiff_t i = grid.Index(p.x, p.y);
  grid.cells.origin[i] =
      FreshOutside(p.x, p.y, tables().props[grid.cells.origin[i].material].crumbles_into, salt);
  if (Charged(i)) grid.charged = true;
  air.Dirty(grid, p.x, p.y, p.x, p.y);
  MarkCells(p.x, p.y, p.x, p.y, /*and_next=*/false);
}

}  // namespace sandfall
