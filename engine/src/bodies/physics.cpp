// Physics: the Box2D 2.4 world behind bodies/physics.h, and the unit conversions at its edge.
#include "bodies/physics.h"

#include <box2d/b2_time_of_impact.h>
#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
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

/// The least stride (Step), cells: half the half width of a one-cell line.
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
    world.SetContinuousPhysics(false);  // a sweep of the fast bodies alone instead (Step)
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

  /// Takes out of `v` its parts into the surfaces body `b` touches (those its contacts' solver
  /// stops); whether there were any.
  static bool OffTouched(const b2Body& b, b2Vec2& v) {
    bool any = false;
    for (const b2ContactEdge* e = b.GetContactList(); e != nullptr; e = e->next) {
      b2Contact* c = e->contact;
      if (!c->IsTouching() || !c->IsEnabled()) continue;
      b2WorldManifold wm;
      c->GetWorldManifold(&wm);
      // From the other towards this body.
      const b2Vec2 n = c->GetFixtureB()->GetBody() == &b ? wm.normal : -wm.normal;
      const float into = b2Dot(v, n);
      if (into < 0) v -= into * n, any = true;
    }
    return any;
  }

  /// Where a body first meets the static world in a step: the share of its motion it makes
  /// before, and which of its fixtures meets which edge (null if none).
  struct Impact {
    float share = 1;
    const b2Fixture* fixture = nullptr;
    const b2Fixture* edge = nullptr;
    int32 child = 0;
  };

  /// The share of its motion over a step (at velocity `v` for `dt`, turning at its angular
  /// velocity) that body `b` makes before one of its polygons first touches an edge of the static
  /// world's outline (not the walls round it, which are thick): 1 if none is in its way. Box2D's
  /// broad phase gives the edges whose boxes meet each polygon's box swept over the step; Box2D's
  /// time of impact says when the two meet.
  Impact FirstImpact(const b2Body& b, const b2Vec2& v, float dt) const {
    b2Sweep sweep;
    sweep.localCenter = b.GetLocalCenter();
    sweep.c0 = b.GetWorldCenter();
    sweep.c = sweep.c0 + dt * v;
    sweep.a0 = b.GetAngle();
    sweep.a = sweep.a0 + dt * b.GetAngularVelocity();
    sweep.alpha0 = 0;
    b2Sweep still;  // the static bodies sit at the origin
    still.localCenter.SetZero(), still.c0.SetZero(), still.c.SetZero();
    still.a0 = still.a = still.alpha0 = 0;
    const b2BroadPhase& broad = world.GetContactManager().m_broadPhase;
    struct Edges {
      const b2BroadPhase* broad;
      const b2Body* walls;
      std::vector<const b2FixtureProxy*>* found;
      bool QueryCallback(int32 id) {
        const auto* p = static_cast<const b2FixtureProxy*>(broad->GetUserData(id));
        const b2Body* owner = p->fixture->GetBody();
        if (owner->GetType() == b2_staticBody && owner != walls) found->push_back(p);
        return true;
      }
    };
    // The edges it touches already: their contacts are Box2D's to solve in the step.
    std::vector<std::pair<const b2Fixture*, int32>>& touching = touching_scratch;
    touching.clear();
    for (const b2ContactEdge* e = b.GetContactList(); e != nullptr; e = e->next) {
      const b2Contact* c = e->contact;
      if (!c->IsTouching()) continue;
      if (c->GetFixtureA()->GetBody() == &b)
        touching.emplace_back(c->GetFixtureB(), c->GetChildIndexB());
      else
        touching.emplace_back(c->GetFixtureA(), c->GetChildIndexA());
    }
    std::vector<const b2FixtureProxy*>& found = edges_scratch;
    Impact first;
    const b2Vec2 move = dt * v;
    const float turn = std::abs(dt * b.GetAngularVelocity());
    for (const b2Fixture* f = b.GetFixtureList(); f != nullptr; f = f->GetNext()) {
      if (f->GetType() != b2Shape::e_polygon) continue;
      // Its box now, swept along the move, and grown by what turning may add at its reach.
      b2AABB box = f->GetAABB(0);
      const b2Vec2 half = 0.5f * (box.upperBound - box.lowerBound);
      const float reach = turn * half.Length();
      const b2Vec2 grow(reach + meter, reach + meter);
      box.lowerBound += b2Min(move, b2Vec2_zero) - grow;
      box.upperBound += b2Max(move, b2Vec2_zero) + grow;
      found.clear();
      Edges query{&broad, walls, &found};
      broad.Query(&query, box);
      if (found.empty()) continue;
      b2TOIInput in;
      in.proxyA.Set(f->GetShape(), 0);
      in.sweepA = sweep;
      in.sweepB = still;
      in.tMax = first.share;
      for (const b2FixtureProxy* p : found) {
        const std::pair<const b2Fixture*, int32> edge(p->fixture, p->childIndex);
        if (std::find(touching.begin(), touching.end(), edge) != touching.end()) continue;
        in.proxyB.Set(p->fixture->GetShape(), p->childIndex);
        b2TOIOutput out;
        b2TimeOfImpact(&out, &in);
        // An edge it touches already (or overlaps) is Box2D's contact to solve in the step.
        if (out.state != b2TOIOutput::e_touching || out.t <= 0) continue;
        if (out.t < first.share) first = {out.t, f, p->fixture, p->childIndex}, in.tMax = out.t;
      }
    }
    return first;
  }

  PhysicsDef def;
  int width, height;
  float meter;  // metres per cell
  int chunks_x = 0, chunks_y = 0;
  b2World world;
  b2Body* walls = nullptr;
  std::vector<b2Body*> bodies;
  // By body id: how far it may move in a step before its motion is swept against the static
  // world, cells (Step).
  std::vector<float> stride;
  StrikeListener strikes;
  std::vector<StrikeListener::Sum> struck;  // by body id, over the last step
  std::vector<float> struck_before;         // ... and the impulse of the step before
  std::vector<std::vector<Chain>> chunk_chains;
  std::vector<std::vector<b2Body*>> chunk_statics;  // one static body per chain (null: too short)
  mutable std::vector<const b2FixtureProxy*> edges_scratch;  // FirstImpact's
  mutable std::vector<std::pair<const b2Fixture*, int32>> touching_scratch;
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
  // Box2D takes a body definition's velocity as its origin's and, as the fixtures move its
  // centre of mass off the origin, adds the spin times that offset to it: a body rebuilt at
  // every step a cell of it melted gained that each time, and a block of ice bobbed deeper and
  // deeper. The velocity given is its centre of mass's, as State gives it.
  body->SetLinearVelocity(def.linearVelocity);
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
  const b2Vec2 c = body->GetWorldCenter();
  s.pose = {p.x * cells, p.y * cells, body->GetAngle()};
  s.cx = c.x * cells, s.cy = c.y * cells;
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

float Physics::SetBuoyancy(int id, float surface, float density, float drag) {
  Impl& m = *impl_;
  if (id < 0 || id >= Bodies() || m.bodies[static_cast<size_t>(id)] == nullptr) return 0.0f;
  b2Body* body = m.bodies[static_cast<size_t>(id)];
  const float cells = m.def.cells_per_meter;
  auto depth = [&](b2Vec2 p) { return p.y - surface; };  // below the surface: positive
  // Each convex shape cut by the surface (the part under it is convex too): its area and the
  // first moments of that part, by the shoelace formula, in grid cells.
  double area = 0, mx = 0, my = 0, whole = 0;
  for (const b2Fixture* f = body->GetFixtureList(); f != nullptr; f = f->GetNext()) {
    if (f->GetType() != b2Shape::e_polygon) continue;
    const auto* shape = static_cast<const b2PolygonShape*>(f->GetShape());
    b2Vec2 v[b2_maxPolygonVertices];
    for (int i = 0; i < shape->m_count; ++i)
      v[i] = cells * body->GetWorldPoint(shape->m_vertices[i]);
    b2Vec2 under[b2_maxPolygonVertices + 1];
    int n = 0;
    for (int i = 0; i < shape->m_count; ++i) {
      const b2Vec2 p = v[i], q = v[(i + 1) % shape->m_count];
      whole += 0.5 * (static_cast<double>(p.x) * q.y - static_cast<double>(q.x) * p.y);
      const float dp = depth(p), dq = depth(q);
      if (dp >= 0) under[n++] = p;
      if ((dp >= 0) != (dq >= 0)) under[n++] = p + (dp / (dp - dq)) * (q - p);
    }
    for (int i = 0; i < n; ++i) {
      const b2Vec2 p = under[i], q = under[(i + 1) % n];
      const double c = static_cast<double>(p.x) * q.y - static_cast<double>(q.x) * p.y;
      area += 0.5 * c;
      mx += c * (static_cast<double>(p.x) + q.x) / 6.0;
      my += c * (static_cast<double>(p.y) + q.y) / 6.0;
    }
  }
  if (area <= 0 || whole <= 0) {
    Dry(id);
    return 0.0f;
  }
  // The displaced liquid's mass in Box2D's units (as AddBody's densities: kg/m^3 over 1000, per
  // area), times gravity, upwards.
  const float share = static_cast<float>(std::min(area / whole, 1.0));
  const float weight =
      density / 1000.0f * static_cast<float>(area) * m.meter * m.meter * m.world.GetGravity().y;
  body->ApplyForce(b2Vec2(0.0f, -weight),
                   m.Meters(static_cast<float>(mx / area), static_cast<float>(my / area)), false);
  // Box2D's damping is per second: a share `drag` of the speed per step is about drag * 60 / s.
  body->SetLinearDamping(drag * share * m.def.steps_per_second);
  body->SetAngularDamping(drag * share * m.def.steps_per_second);
  return share;
}

void Physics::Dry(int id) {
  Impl& m = *impl_;
  if (id < 0 || id >= Bodies() || m.bodies[static_cast<size_t>(id)] == nullptr) return;
  m.bodies[static_cast<size_t>(id)]->SetLinearDamping(0.0f);
  m.bodies[static_cast<size_t>(id)]->SetAngularDamping(0.0f);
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
  // A changed chunk and its eight neighbours are traced again: their chains meet its own.
  std::vector<uint8_t> retrace(static_cast<size_t>(cw) * ch, 0);
  for (int cy = 0; cy < ch; ++cy) {
    for (int cx = 0; cx < cw; ++cx) {
      const size_t at = static_cast<size_t>(cy) * cw + cx;
      if (at >= changed.size() || !changed[at]) continue;
      for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, ch - 1); ++y) {
        for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, cw - 1); ++x) {
          retrace[static_cast<size_t>(y) * cw + x] = 1;
        }
      }
    }
  }
  int replaced = 0;
  RunCache runs;  // the chunks traced side by side read each other's runs
  for (int cy = 0; cy < ch; ++cy) {
    for (int cx = 0; cx < cw; ++cx) {
      const size_t at = static_cast<size_t>(cy) * cw + cx;
      if (!retrace[at]) continue;
      auto chains =
          CutChains(ChunkChains(solid, kSolid, cx, cy, m.def.chunk_size, m.def.tolerance, &runs));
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
  // 29 s against 8 s). Cutting the whole world's step into sub-steps short enough for the fastest
  // body near the static world cost nearly as much (shards of glass thrown down slopes took eight
  // or more Box2D steps a step for fifty bodies). Here only a fast body near a static shape is
  // looked at: a body may cross an edge of the outline only if its centre gets behind it (where a
  // one-sided chain no longer pushes it back), so a body that would move further than its stride
  // along an axis (half the half width of its thinnest part: a quarter of a cell for a one-cell
  // line, 2.5 cells for a 10x10 block) has its motion of the step swept against the static edges
  // in its way (not those it touches already, whose contacts Box2D solves), and is slowed for
  // this step to arrive where it first touches one. The speed taken is given back after the
  // step, so that at the next step Box2D meets the impact at the body's full speed, as its own
  // continuous collision would (advance to the time of impact, then solve the contact), and the
  // bodies that strike glass or shatter see the same speeds. A fast body far from any static shape,
  // falling through the open air, is stepped whole, as a step of Box2D's integrates gravity as the
  // engine's cells do.
  const float dt = 1.0f / m.def.steps_per_second;
  const float per_cell = m.meter / dt;  // m/s of a cell a step
  const b2Vec2 gravity = m.world.GetGravity();
  struct Slowed {
    b2Body* body;
    b2Vec2 taken;  // linear velocity taken for the step
    float spin;    // angular velocity taken
    Impl::Impact impact;
  };
  std::vector<Slowed> slowed;
  for (size_t id = 0; id < m.bodies.size(); ++id) {
    b2Body* b = m.bodies[id];
    if (b == nullptr || !b->IsAwake()) continue;
    // The velocity it moves at through this step: Box2D adds the step's gravity first.
    const b2Vec2 v = b->GetLinearVelocity() + dt * b->GetGravityScale() * gravity;
    const float need = std::max(std::abs(v.x), std::abs(v.y)) / (m.stride[id] * per_cell);
    if (need <= 1) continue;
    // Swept, its motion into a surface it touches is left out: that the contact solver stops
    // (a body sliding on the floor would else be seen to sink into the next edge of it).
    b2Vec2 swept = v;
    Impl::OffTouched(*b, swept);
    // A body at rest on the ground, or one sliding slower than its stride, has nothing to sweep.
    if (std::max(std::abs(swept.x), std::abs(swept.y)) <= m.stride[id] * per_cell) continue;
    const Impl::Impact impact = m.FirstImpact(*b, swept, dt);
    const float share = impact.share;  // of its motion it may make in this step
    if (share >= 1) continue;
    const float w = b->GetAngularVelocity();
    slowed.push_back({b, (1 - share) * v, (1 - share) * w, impact});
    b->SetLinearVelocity(b->GetLinearVelocity() - (1 - share) * v);
    b->SetAngularVelocity(share * w);
  }
  for (size_t i = 0; i < m.struck.size(); ++i) m.struck_before[i] = m.struck[i].impulse;
  std::fill(m.struck.begin(), m.struck.end(), StrikeListener::Sum{});
  m.world.Step(dt, m.def.velocity_iterations, m.def.position_iterations);
  m.world.ClearForces();
  // What was taken is given back but for its part into a surface the body touched in the step:
  // that part Box2D has already stopped (the body was slowed for an edge further on than one it
  // was resting on), and given back it would drive the body on into the surface step after step.
  for (Slowed& s : slowed) {
    if (Impl::OffTouched(*s.body, s.taken)) s.spin = 0;
    // It arrived at the edge with the speed it had in the step; the next step adds its gravity
    // again before Box2D meets the contact, and what of that is into the edge the edge holds (so
    // a block dropped on a pedestal strikes it as fast as it fell, not a step's gravity faster).
    b2DistanceInput in;
    in.proxyA.Set(s.impact.fixture->GetShape(), 0);
    in.proxyB.Set(s.impact.edge->GetShape(), s.impact.child);
    in.transformA = s.body->GetTransform();
    in.transformB.SetIdentity();
    in.useRadii = false;
    b2SimplexCache cache;
    cache.count = 0;
    b2DistanceOutput out;
    b2Distance(&out, &cache, &in);
    const b2Vec2 gap = out.pointB - out.pointA;
    if (out.distance > b2_epsilon) {
      const b2Vec2 n = (1.0f / out.distance) * gap;  // from the body towards the edge
      const float held = b2Dot(dt * s.body->GetGravityScale() * gravity, n);
      if (held > 0) s.taken -= held * n;
    }
    s.body->SetLinearVelocity(s.body->GetLinearVelocity() + s.taken);
    s.body->SetAngularVelocity(s.body->GetAngularVelocity() + s.spin);
  }
}

}  // namespace sandfall::bodies
