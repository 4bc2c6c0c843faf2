// Physics: the Box2D 2.4 world behind bodies/physics.h, and the unit conversions at its edge.
#include "bodies/physics.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace sandfall::bodies {

static_assert(kMaxPolygonVertices == b2_maxPolygonVertices,
              "the shapes module cuts polygons to Box2D's vertex limit");

/// Sums the impulses that bodies' contacts with other bodies took in a step, per body (its id + 1
/// is its user data): a brittle body struck hard by another breaks (bodies/shatter.h).
struct StrikeListener : b2ContactListener {
  struct Sum {
    float impulse = 0, x = 0, y = 0;  // Box2D units; x, y weighted by impulse
  };
  std::vector<Sum>* sums = nullptr;
  void PostSolve(b2Contact* contact, const b2ContactImpulse* impulse) override {
    b2Body* a = contact->GetFixtureA()->GetBody();
    b2Body* b = contact->GetFixtureB()->GetBody();
    if (a->GetType() != b2_dynamicBody || b->GetType() != b2_dynamicBody) return;
    b2WorldManifold m;
    contact->GetWorldManifold(&m);
    for (int i = 0; i < impulse->count && i < contact->GetManifold()->pointCount; ++i) {
      const float j = impulse->normalImpulses[i];
      for (b2Body* body : {a, b}) {
        Sum& s = (*sums)[static_cast<size_t>(body->GetUserData().pointer - 1)];
        s.impulse += j, s.x += j * m.points[i].x, s.y += j * m.points[i].y;
      }
    }
  }
};

namespace {

/// The least a body may move in a sub-step, cells: half the half width of a one-cell line.
constexpr float kLeastStride = 1.0f / 4.0f;

float PolygonArea(const ConvexPolygon& p) {
  int64_t twice = 0;
  for (int i = 0; i < p.count; ++i) {
    const Point a = p.v[static_cast<size_t>(i)], b = p.v[static_cast<size_t>((i + 1) % p.count)];
    twice += int64_t{a.x} * b.y - int64_t{b.x} * a.y;
  }
  return static_cast<float>(std::abs(twice)) / 2.0f;
}

/// How wide a convex polygon is across its thinnest way: of its edges' lines, the one its
/// furthest vertex is nearest to.
float PolygonWidth(const ConvexPolygon& p) {
  float least = INFINITY;
  for (int i = 0; i < p.count; ++i) {
    const Point a = p.v[static_cast<size_t>(i)], b = p.v[static_cast<size_t>((i + 1) % p.count)];
    const float ex = static_cast<float>(b.x - a.x), ey = static_cast<float>(b.y - a.y);
    const float length = std::sqrt(ex * ex + ey * ey);
    if (length == 0) continue;
    float far = 0;
    for (int k = 0; k < p.count; ++k) {
      const Point c = p.v[static_cast<size_t>(k)];
      const float d =
          std::abs(ex * static_cast<float>(c.y - a.y) - ey * static_cast<float>(c.x - a.x));
      far = std::max(far, d / length);
    }
    least = std::min(least, far);
  }
  return least;
}

}  // namespace

struct Physics::Impl {
  explicit Impl(const PhysicsDef& d, int w, int h)
      : def(d),
        width(w),
        height(h),
        meter(1.0f / d.cells_per_meter),
        world(b2Vec2(0.0f, d.gravity * d.steps_per_second * d.steps_per_second * meter)) {
    world.SetAllowSleeping(def.sleep);
    world.SetContinuousPhysics(false);  // sub-steps instead (Step)
    world.SetAutoClearForces(false);
    strikes.sums = &struck;
    world.SetContactListener(&strikes);
    chunks_x = (width + def.chunk_size - 1) / def.chunk_size;
    chunks_y = (height + def.chunk_size - 1) / def.chunk_size;
    chunk_chains.resize(static_cast<size_t>(chunks_x) * chunks_y);
    chunk_statics.resize(chunk_chains.size());
    AddWalls();
  }

  b2Vec2 Meters(float x, float y) const { return {x * meter, y * meter}; }
  b2Vec2 Meters(Point p) const { return Meters(static_cast<float>(p.x), static_cast<float>(p.y)); }

  /// Boxes just outside the four sides, as thick as a chunk: the edge is a wall.
  void AddWalls() {
    b2BodyDef def_walls;
    walls = world.CreateBody(&def_walls);
    const float t = static_cast<float>(def.chunk_size), w = static_cast<float>(width),
                h = static_cast<float>(height);
    const float boxes[4][4] = {
        {-t, -t, 0.0f, h + t}, {w, -t, w + t, h + t}, {0.0f, -t, w, 0.0f}, {0.0f, h, w, h + t}};
    for (const auto& b : boxes) {
      b2PolygonShape shape;
      const b2Vec2 lo = Meters(b[0], b[1]), hi = Meters(b[2], b[3]);
      shape.SetAsBox(0.5f * (hi.x - lo.x), 0.5f * (hi.y - lo.y), 0.5f * (lo + hi), 0.0f);
      b2FixtureDef fixture;
      fixture.shape = &shape;
      fixture.friction = def.friction;
      walls->CreateFixture(&fixture);
    }
  }

  /// Puts the chunk's new chains in place of its old ones. A chain that is in both keeps its
  /// body, so the bodies touching it keep their contacts (and Box2D their warm start), and
  /// Box2D's broad phase takes in only the chains that changed.
  ///
  /// Each chain is a static body of its own: Box2D 2.4 looks for an existing contact by walking
  /// the whole contact list of one of the two bodies, at every pair its broad phase reports, so
  /// a chunk's chains on one body (whose list holds every contact of every body near any of
  /// them) cost the square of the bodies jostling in the chunk. (Small convex loops as solid
  /// polygons, one proxy each, were tried: the soak with bodies took several times longer.)
  void Rebuild(int cx, int cy, std::vector<Chain> chains) {
    const size_t at = static_cast<size_t>(cy) * chunks_x + cx;
    std::vector<Chain>& old = chunk_chains[at];
    std::vector<b2Body*>& statics = chunk_statics[at];
    std::vector<b2Body*> kept(chains.size(), nullptr);
    std::vector<uint8_t> matched(old.size(), 0);
    for (size_t n = 0; n < chains.size(); ++n) {
      for (size_t o = 0; o < old.size(); ++o) {
        if (matched[o] || statics[o] == nullptr || !(old[o] == chains[n])) continue;
        matched[o] = 1;
        kept[n] = statics[o];
        break;
      }
    }
    // Box2D lets a sleeping body sleep on when the ground under it is destroyed: the bodies
    // touching a chain that goes are woken.
    for (size_t o = 0; o < old.size(); ++o) {
      if (matched[o] || statics[o] == nullptr) continue;
      for (b2ContactEdge* e = statics[o]->GetContactList(); e != nullptr; e = e->next)
        if (e->contact->IsTouching()) e->other->SetAwake(true);
      world.DestroyBody(statics[o]);
    }
    std::vector<b2Vec2> v;
    for (size_t n = 0; n < chains.size(); ++n) {
      if (kept[n] != nullptr) continue;
      const Chain& c = chains[n];
      b2FixtureDef fixture;
      fixture.friction = def.friction;
      fixture.restitution = def.restitution;
      b2ChainShape chain;
      v.clear();
      for (Point p : c.points) v.push_back(Meters(p));
      if (c.closed) {
        if (v.size() < 3) continue;
        chain.CreateLoop(v.data(), static_cast<int32>(v.size()));
      } else {
        if (v.size() < 2) continue;
        chain.CreateChain(v.data(), static_cast<int32>(v.size()), Meters(c.prev), Meters(c.next));
      }
      fixture.shape = &chain;
      b2BodyDef body;
      kept[n] = world.CreateBody(&body);
      kept[n]->CreateFixture(&fixture);
    }
    old = std::move(chains);
    statics = std::move(kept);
  }

  /// Whether a shape of the static world's outline (not the walls round it, which are thick)
  /// overlaps `box`, by Box2D's broad phase.
  bool NearStatic(const b2AABB& box) const {
    struct Query : b2QueryCallback {
      const b2Body* walls = nullptr;
      bool found = false;
      bool ReportFixture(b2Fixture* f) override {
        const b2Body* b = f->GetBody();
        found = b->GetType() == b2_staticBody && b != walls;
        return !found;
      }
    } query;
    query.walls = walls;
    world.QueryAABB(&query, box);
    return query.found;
  }

  PhysicsDef def;
  int width, height;
  float meter;  // metres per cell
  int chunks_x = 0, chunks_y = 0;
  b2World world;
  b2Body* walls = nullptr;
  std::vector<b2Body*> bodies;
  // By body id: how far it may move in a sub-step, cells (Step).
  std::vector<float> stride;
  StrikeListener strikes;
  std::vector<StrikeListener::Sum> struck;  // by body id, over the last step
  std::vector<float> struck_before;         // ... and the impulse of the step before
  std::vector<std::vector<Chain>> chunk_chains;
  std::vector<std::vector<b2Body*>> chunk_statics;  // one static body per chain (null: too short)
};

Physics::Physics(const PhysicsDef& def, int width, int height)
    : impl_(std::make_unique<Impl>(def, width, height)) {}

Physics::~Physics() = default;

int Physics::AddBody(std::span<const ConvexPolygon> polygons, float density, const Pose& pose,
                     float vx, float vy, float spin) {
  Impl& m = *impl_;
  const float sps = m.def.steps_per_second;
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = m.Meters(pose.x, pose.y);
  def.angle = pose.angle;
  def.linearVelocity = m.Meters(vx * sps, vy * sps);
  def.angularVelocity = spin * sps;
  def.userData.pointer = m.bodies.size() + 1;
  b2Body* body = m.world.CreateBody(&def);
  float thinnest = INFINITY;  // of its polygons of a cell or more, cells across
  for (const ConvexPolygon& p : polygons) {
    if (!IsValidPolygon(p)) continue;
    if (PolygonArea(p) >= 1.0f) thinnest = std::min(thinnest, PolygonWidth(p));
    b2Vec2 v[b2_maxPolygonVertices];
    for (int i = 0; i < p.count; ++i) v[i] = m.Meters(p.v[static_cast<size_t>(i)]);
    b2PolygonShape shape;
    shape.Set(v, p.count);
    b2FixtureDef fixture;
    fixture.shape = &shape;
    // Box2D's density is per area; a cell is a column of the same depth for every material, so
    // only the ratios matter: kg/m^3 over 1000 keeps masses near 1, where its solver is tuned.
    fixture.density = density / 1000.0f;
    fixture.friction = m.def.friction;
    fixture.restitution = m.def.restitution;
    body->CreateFixture(&fixture);
  }
  m.bodies.push_back(body);
  // A quarter of its thinnest part: its centre stays in front of any edge it meets.
  m.stride.push_back(std::max(kLeastStride, std::isinf(thinnest) ? 0.0f : thinnest / 4.0f));
  m.struck.emplace_back();
  m.struck_before.push_back(0.0f);
  return static_cast<int>(m.bodies.size()) - 1;
}

void Physics::RemoveBody(int id) {
  Impl& m = *impl_;
  if (id < 0 || id >= Bodies() || m.bodies[static_cast<size_t>(id)] == nullptr) return;
  m.world.DestroyBody(m.bodies[static_cast<size_t>(id)]);
  m.bodies[static_cast<size_t>(id)] = nullptr;
}

BodyState Physics::State(int id) const {
  const Impl& m = *impl_;
  BodyState s;
  if (id < 0 || id >= Bodies() || m.bodies[static_cast<size_t>(id)] == nullptr) return s;
  const b2Body* body = m.bodies[static_cast<size_t>(id)];
  const float cells = m.def.cells_per_meter, sps = m.def.steps_per_second;
  const b2Vec2 p = body->GetPosition(), v = body->GetLinearVelocity();
  s.pose = {p.x * cells, p.y * cells, body->GetAngle()};
  s.vx = v.x * cells / sps;
  s.vy = v.y * cells / sps;
  s.spin = body->GetAngularVelocity() / sps;
  s.awake = body->IsAwake();
  return s;
}

void Physics::SetAwake(int id, bool awake) {
  if (id < 0 || id >= Bodies() || impl_->bodies[static_cast<size_t>(id)] == nullptr) return;
  impl_->bodies[static_cast<size_t>(id)]->SetAwake(awake);
}

void Physics::SetVelocity(int id, float vx, float vy, float spin) {
  Impl& m = *impl_;
  if (id < 0 || id >= Bodies() || m.bodies[static_cast<size_t>(id)] == nullptr) return;
  b2Body* body = m.bodies[static_cast<size_t>(id)];
  const float cells = m.def.cells_per_meter, sps = m.def.steps_per_second;
  body->SetLinearVelocity(b2Vec2(vx * sps / cells, vy * sps / cells));
  body->SetAngularVelocity(spin * sps);
}

void Physics::Float(int id, float cells, float density, float x, float y, float drag) {
  Impl& m = *impl_;
  if (id < 0 || id >= Bodies() || m.bodies[static_cast<size_t>(id)] == nullptr) return;
  b2Body* body = m.bodies[static_cast<size_t>(id)];
  // The displaced liquid's mass in Box2D's units (as AddBody's densities: kg/m^3 over 1000, per
  // area), times gravity, upwards.
  const float area = cells * m.meter * m.meter;
  const float weight = density / 1000.0f * area * m.world.GetGravity().y;
  body->ApplyForce(b2Vec2(0.0f, -weight), m.Meters(x, y), false);
  // Box2D's damping is per second: a share `drag` of the speed per step is about drag * 60 / s.
  body->SetLinearDamping(drag * m.def.steps_per_second);
  body->SetAngularDamping(drag * m.def.steps_per_second);
}

Physics::Struck Physics::StruckBy(int id) const {
  const Impl& m = *impl_;
  Struck out;
  if (id < 0 || id >= Bodies() || m.bodies[static_cast<size_t>(id)] == nullptr) return out;
  const StrikeListener::Sum& s = m.struck[static_cast<size_t>(id)];
  // A load resting on the body pushes as hard every step: only what is new is a blow.
  const float blow = s.impulse - m.struck_before[static_cast<size_t>(id)];
  const float mass = m.bodies[static_cast<size_t>(id)]->GetMass();
  if (blow <= 0 || mass <= 0) return out;
  const float cells = m.def.cells_per_meter;
  out.speed = blow / mass * cells / m.def.steps_per_second;
  out.x = s.x / s.impulse * cells, out.y = s.y / s.impulse * cells;
  return out;
}

int Physics::Bodies() const {
  return static_cast<int>(impl_->bodies.size());
}

float Physics::Mass(int id) const {
  if (id < 0 || id >= Bodies() || impl_->bodies[static_cast<size_t>(id)] == nullptr) return 0.0f;
  return impl_->bodies[static_cast<size_t>(id)]->GetMass();
}

int Physics::UpdateStatic(const MaskView& solid, std::span<const uint8_t> changed) {
  Impl& m = *impl_;
  const int cw = m.chunks_x, ch = m.chunks_y;
  std::vector<uint8_t> look(static_cast<size_t>(cw) * ch, 0);
  for (int cy = 0; cy < ch; ++cy) {
    for (int cx = 0; cx < cw; ++cx) {
      const size_t at = static_cast<size_t>(cy) * cw + cx;
      if (at >= changed.size() || !changed[at]) continue;
      for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, ch - 1); ++y) {
        for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, cw - 1); ++x) {
          look[static_cast<size_t>(y) * cw + x] = 1;
        }
      }
    }
  }
  int replaced = 0;
  for (int cy = 0; cy < ch; ++cy) {
    for (int cx = 0; cx < cw; ++cx) {
      const size_t at = static_cast<size_t>(cy) * cw + cx;
      if (!look[at]) continue;
      auto chains = ChunkChains(solid, kSolid, cx, cy, m.def.chunk_size, m.def.tolerance);
      if (chains == m.chunk_chains[at]) continue;
      m.Rebuild(cx, cy, std::move(chains));
      ++replaced;
    }
  }
  return replaced;
}

int Physics::StaticChains(int cx, int cy) const {
  const Impl& m = *impl_;
  if (cx < 0 || cy < 0 || cx >= m.chunks_x || cy >= m.chunks_y) return 0;
  return static_cast<int>(m.chunk_chains[static_cast<size_t>(cy) * m.chunks_x + cx].size());
}

void Physics::Step() {
  Impl& m = *impl_;
  // Box2D 2.4's continuous collision (time of impact against the static world) keeps a fast body
  // from passing through a thin wall, but it costs far more than the step it guards: each impact
  // it finds makes it compute the time of impact of every contact of the world again and look
  // for new pairs, and a heap of bodies jostling among specks of stone in water spent nine tenths
  // of the soak's time there (tests/engine/soak_test.cpp painted with bodies on, 67x129 cells:
  // 29 s against 8 s). It is off; a step with a fast body near the static world is cut instead
  // into sub-steps short enough that no body crosses an edge of the outline in one: a body may
  // cross one only if its centre gets behind the edge (where a one-sided chain no longer pushes
  // it back), so each sub-step moves a body at most its stride along an axis, half the half
  // width of its thinnest part (a quarter of a cell for a one-cell line; a 10x10 block may move
  // 2.5 cells, so fifty blocks tumbling down slopes at two cells a step need no sub-steps). A fast
  // body far from any static shape, falling through the open air, is stepped whole, as a step of
  // Box2D's integrates gravity as the engine's cells do.
  const float dt = 1.0f / m.def.steps_per_second;
  const float per_cell = m.meter / dt;  // m/s of a cell a step
  float most = 1;                       // sub-steps the fast bodies near a static shape need
  for (size_t id = 0; id < m.bodies.size(); ++id) {
    const b2Body* b = m.bodies[id];
    if (b == nullptr || !b->IsAwake()) continue;
    const b2Vec2 v = b->GetLinearVelocity();
    const float need = std::max(std::abs(v.x), std::abs(v.y)) / (m.stride[id] * per_cell);
    if (need <= most) continue;
    b2AABB box;
    bool any = false;
    for (const b2Fixture* f = b->GetFixtureList(); f != nullptr; f = f->GetNext()) {
      const b2AABB a = f->GetAABB(0);
      box = any ? b2AABB{b2Min(box.lowerBound, a.lowerBound), b2Max(box.upperBound, a.upperBound)}
                : a;
      any = true;
    }
    if (!any) continue;
    // Its fixtures' boxes swept along its motion in this step, with a cell to spare.
    const b2Vec2 move = dt * v, spare(m.meter, m.meter);
    box.lowerBound += b2Min(move, b2Vec2_zero) - spare;
    box.upperBound += b2Max(move, b2Vec2_zero) + spare;
    if (m.NearStatic(box)) most = need;
  }
  const int steps = std::max(1, static_cast<int>(std::ceil(most)));
  for (size_t i = 0; i < m.struck.size(); ++i) m.struck_before[i] = m.struck[i].impulse;
  std::fill(m.struck.begin(), m.struck.end(), StrikeListener::Sum{});
  // The forces given for the step (buoyancy) act over all of its sub-steps.
  for (int k = 0; k < steps; ++k)
    m.world.Step(dt / static_cast<float>(steps), m.def.velocity_iterations,
                 m.def.position_iterations);
  m.world.ClearForces();
}

}  // namespace sandfall::bodies
