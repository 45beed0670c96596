#include "engine/world.hpp"

#include "engine/raycast.hpp"

#include <box2d/b2_distance.h>
#include <box2d/box2d.h>
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cfloat>
#include <cmath>
#include <mutex>
#include <stdexcept>

namespace evonav::engine {

namespace {

// Box2D's per-step limits, with a margin so float rounding never triggers its clipping.
constexpr double kMaxSubstepTranslation = 0.95 * b2_maxTranslation;  // units
constexpr double kMaxSubstepRotation = 0.95 * b2_maxRotation;        // rad

// The kinds of maze element a wall fixture stands for (in its user data, with the element's index).
constexpr std::uintptr_t kSegmentFixture = 1, kBoxFixture = 2, kCircleFixture = 3;

class CollectNearby final : public b2QueryCallback {
 public:
  CollectNearby(std::vector<b2Fixture*>& out, const b2Body* skip) : out_(out), skip_(skip) {}
  bool ReportFixture(b2Fixture* f) override {
    if (f->GetBody() != skip_) out_.push_back(f);
    return true;
  }

 private:
  std::vector<b2Fixture*>& out_;
  const b2Body* skip_;
};

// A wall fixture's place in fixture order (segments with the border, then boxes, then circles), from its tag
// (kind, index).
std::size_t wall_index(b2Fixture* f, std::size_t segments, std::size_t boxes) {
  const std::uintptr_t t = f->GetUserData().pointer;
  const std::size_t first[] = {0, 0, segments, segments + boxes};
  return first[t >> 32] + (t & 0xffffffffu) - 1;
}

// The broad-phase boxes of the walls, read from Box2D's tree: fat[i] is the box b2World::QueryAABB tests for wall i.
struct FatBoxes {
  bool QueryCallback(int32 proxy) {
    b2Fixture* f = static_cast<const b2FixtureProxy*>(broad_phase->GetUserData(proxy))->fixture;
    if (f->GetBody() != walls) return true;
    const std::size_t i = wall_index(f, segments, boxes);
    fat.at(i) = broad_phase->GetFatAABB(proxy);
    ++found;
    return true;
  }
  const b2BroadPhase* broad_phase = nullptr;
  const b2Body* walls = nullptr;
  std::size_t segments = 0, boxes = 0, found = 0;
  std::vector<b2AABB> fat;
};

std::atomic<int> nearby_scan_limit_{128};  // BM_OneStepEpisodeByWalls: scanning costs less up to ~150 walls

}  // namespace

void init_box2d() {
  static std::once_flag once;
  std::call_once(once, [] {
    // Creating one contact of every shape pair fills Box2D's static contact registers.
    b2World w({0.0f, 0.0f});
    b2BodyDef def;
    b2Body* ground = w.CreateBody(&def);
    b2EdgeShape edge;
    edge.SetTwoSided({-1, 0}, {1, 0});
    ground->CreateFixture(&edge, 0.0f);
    b2PolygonShape box;
    box.SetAsBox(0.5f, 0.5f);
    ground->CreateFixture(&box, 0.0f);
    b2CircleShape circle;
    circle.m_radius = 0.5f;
    ground->CreateFixture(&circle, 0.0f);
    def.type = b2_dynamicBody;
    b2Body* body = w.CreateBody(&def);
    body->CreateFixture(&circle, 1.0f);
    w.Step(0.01f, 1, 1);
  });
}

std::string box2d_version() { return fmt::format("{}.{}.{}", b2_version.major, b2_version.minor, b2_version.revision); }

World::World(const mazes::Maze& maze, const RobotSpec& spec) : maze_(maze), spec_(spec) {
  init_box2d();
  world_ = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
  world_->SetAllowSleeping(false);
  world_->SetContinuousPhysics(true);

  b2BodyDef wall_def;  // static by default
  walls_ = world_->CreateBody(&wall_def);
  b2FixtureDef fd;
  fd.friction = 0.0f;
  fd.restitution = 0.0f;
  // Each wall fixture carries which maze element it is (kind, index), for the clearance check through the tree.
  const auto all = maze_.all_segments();
  segments_ = all;
  std::size_t index = 0;
  const auto tag = [&](std::uintptr_t kind) { fd.userData.pointer = (kind << 32) | (index++ + 1); };
  for (const auto& s : all) {
    tag(kSegmentFixture);
    b2EdgeShape e;
    e.SetTwoSided(to_units(s.a), to_units(s.b));
    e.m_radius = 0.0f;  // exact geometry: no skin around walls
    fd.shape = &e;
    walls_->CreateFixture(&fd);
  }
  index = 0;
  for (const auto& b : maze_.boxes) {
    tag(kBoxFixture);
    b2PolygonShape p;
    const b2Vec2 lo = to_units(b.lo), hi = to_units(b.hi);
    const b2Vec2 corners[4] = {{lo.x, lo.y}, {hi.x, lo.y}, {hi.x, hi.y}, {lo.x, hi.y}};
    p.Set(corners, 4);
    p.m_radius = 0.0f;
    fd.shape = &p;
    walls_->CreateFixture(&fd);
  }
  index = 0;
  for (const auto& c : maze_.circles) {
    tag(kCircleFixture);
    b2CircleShape cs;
    cs.m_p = to_units(c.centre);
    cs.m_radius = static_cast<float>(c.radius / kCmPerUnit);
    fd.shape = &cs;
    walls_->CreateFixture(&fd);
  }
  // Box2D lists a body's fixtures newest first.
  for (const b2Fixture* f = walls_->GetFixtureList(); f != nullptr; f = f->GetNext()) ray_shapes_.emplace_back(f);
  std::reverse(ray_shapes_.begin(), ray_shapes_.end());
  FatBoxes boxes;
  boxes.broad_phase = &world_->GetContactManager().m_broadPhase;
  boxes.walls = walls_;
  boxes.segments = segments_.size();
  boxes.boxes = maze_.boxes.size();
  boxes.fat.resize(ray_shapes_.size());
  boxes.broad_phase->Query(&boxes, b2AABB{{-FLT_MAX, -FLT_MAX}, {FLT_MAX, FLT_MAX}});
  if (boxes.found != ray_shapes_.size()) throw std::logic_error("world: Box2D's broad phase lacks a wall fixture");
  for (std::size_t k = 0; k < ray_shapes_.size(); ++k) ray_shapes_[k].fat = boxes.fat[k];
}

int World::nearby_scan_limit() { return nearby_scan_limit_.load(std::memory_order_relaxed); }

void World::set_nearby_scan_limit(int walls) { nearby_scan_limit_.store(walls, std::memory_order_relaxed); }

std::vector<int> World::nearby_walls() const {
  std::vector<int> out;
  for (const RayShape* s : nearby_shapes_) out.push_back(static_cast<int>(s - ray_shapes_.data()));
  std::sort(out.begin(), out.end());
  return out;
}

World::~World() = default;

double World::clearance_within(mazes::Vec2 p, double reach) const {
  // The border: distance to the nearest side, negative outside the arena (as mazes::clearance).
  double d = std::min({p.x, maze_.width - p.x, p.y, maze_.height - p.y});
  // Every element within `reach` of p has its (fat) AABB in the query box, so the minimum over the candidates is
  // the clearance whenever that is <= reach, and above reach otherwise: the check costs O(log walls).
  std::vector<b2Fixture*> near;
  CollectNearby collect(near, robot_);
  const double r = reach + 1e-3;
  b2AABB box;
  box.lowerBound = to_units({p.x - r, p.y - r});
  box.upperBound = to_units({p.x + r, p.y + r});
  world_->QueryAABB(&collect, box);
  for (b2Fixture* f : near) {
    const std::uintptr_t t = f->GetUserData().pointer;
    const std::size_t i = (t & 0xffffffffu) - 1;
    switch (t >> 32) {
      case kSegmentFixture: d = std::min(d, mazes::distance_to_segment(p, segments_[i])); break;
      case kBoxFixture: d = std::min(d, mazes::signed_distance_to_box(p, maze_.boxes[i])); break;
      case kCircleFixture: d = std::min(d, mazes::signed_distance_to_circle(p, maze_.circles[i])); break;
      default: break;
    }
  }
  return d;
}

void World::place(const Pose& pose) {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.heading)) {
    throw std::invalid_argument(fmt::format("pose ({}, {}, {} rad) is not finite", pose.x, pose.y, pose.heading));
  }
  if (pose.x < 0.0 || pose.x > maze_.width || pose.y < 0.0 || pose.y > maze_.height) {
    throw std::invalid_argument(fmt::format("pose ({}, {}) lies outside the maze (x in 0..{}, y in 0..{} cm)", pose.x,
                                            pose.y, maze_.width, maze_.height));
  }
  const double c = clearance_within(pose.position(), spec_.radius);
  if (c <= spec_.radius) {
    throw std::invalid_argument(
        fmt::format("pose ({}, {}) puts the robot disc {} a wall or obstacle (clearance {:.4g} "
                    "cm, needs > {} cm)",
                    pose.x, pose.y, c < 0 ? "inside" : "against", c, spec_.radius));
  }
  // A fresh body each time: no contacts or impulses survive from an earlier episode.
  if (robot_ != nullptr) {
    world_->DestroyBody(robot_);
    // Box2D 2.4 only marks a destroyed proxy null in its move buffer and keeps the entry until the next Step, so an
    // episode that never steps Box2D (no collision) would leave one entry more each time: Step(0) empties the
    // buffer (no bodies move, nothing is solved), which keeps the per-episode cost flat.
    world_->Step(0.0f, 1, 1);
  }
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = to_units(pose.position());
  def.angle = static_cast<float>(wrap_angle(pose.heading));  // in double first: 1e41 rad is no float
  def.allowSleep = false;
  robot_ = world_->CreateBody(&def);
  b2CircleShape disc;
  disc.m_radius = static_cast<float>(spec_.radius / kCmPerUnit);
  b2FixtureDef fd;
  fd.shape = &disc;
  fd.density = 1.0f;
  fd.friction = 0.0f;
  fd.restitution = 0.0f;
  robot_->CreateFixture(&fd);
  pose_ = {pose.x, pose.y, wrap_angle(pose.heading)};
  refresh_nearby();
}

void World::refresh_nearby() {
  // Reach of the sensors from the current pose and of the disc during the next step.
  const double reach = (spec_.radius + std::max(spec_.ir_range, spec_.max_step_distance())) / kCmPerUnit + 1e-3;
  const b2Vec2 c = to_units(pose_.position());
  b2AABB box;
  box.lowerBound = {static_cast<float>(c.x - reach), static_cast<float>(c.y - reach)};
  box.upperBound = {static_cast<float>(c.x + reach), static_cast<float>(c.y + reach)};
  nearby_shapes_.clear();
  if (static_cast<int>(ray_shapes_.size()) <= nearby_scan_limit()) {
    // The walls whose box in Box2D's tree meets the query box: what QueryAABB returns (in another order, which no
    // result depends on: the rays take minima, the sweep asks whether any wall is hit). For a few walls, testing
    // them all costs less than walking the tree (the query was 10% of a CPNC run in the training maze).
    for (const RayShape& s : ray_shapes_) {
      if (overlaps(box, s.fat)) nearby_shapes_.push_back(&s);
    }
    return;
  }
  nearby_.clear();
  CollectNearby collect(nearby_, robot_);
  world_->QueryAABB(&collect, box);
  for (b2Fixture* f : nearby_) {
    nearby_shapes_.push_back(&ray_shapes_[wall_index(f, segments_.size(), maze_.boxes.size())]);
  }
}

bool World::sweep_collides(const Pose& from, double v, double omega, double t, Pose* end, double* end_time) {
  if (nearby_shapes_.empty()) return false;
  // Chords of the arc, few enough to be cheap, many enough that each strays less than kArcTolerance.
  const double turn = std::abs(omega * t);
  int pieces = 1;
  if (turn > 0.0 && v != 0.0) {
    const double rho = std::abs(v / omega);
    if (rho > kArcTolerance) {
      if (rho != piece_rho_) {  // the wheels often repeat a command (a CPNC has one per class): reuse the acos
        piece_rho_ = rho;
        max_piece_ = 2.0 * std::acos(1.0 - kArcTolerance / rho);
      }
      pieces = std::max(1, static_cast<int>(std::ceil(turn / max_piece_)));
    }
  }
  const float disc = static_cast<float>(spec_.radius / kCmPerUnit);
  // Every chord end lies on the arc, within |v| t of the start, so every chord's swept box below lies in this box:
  // only the fixtures that meet it can collide (most steps near a wall meet none and skip the chords).
  const double reach = (std::abs(v) * t + spec_.radius) / kCmPerUnit + 1e-3;
  const b2Vec2 centre = to_units(from.position());
  b2AABB all;
  all.lowerBound = {static_cast<float>(centre.x - reach), static_cast<float>(centre.y - reach)};
  all.upperBound = {static_cast<float>(centre.x + reach), static_cast<float>(centre.y + reach)};
  swept_near_.clear();
  for (const RayShape* s : nearby_shapes_) {
    if (overlaps(all, s->aabb)) swept_near_.push_back(s->fixture);
  }
  if (swept_near_.empty()) return false;
  b2DistanceProxy chord;
  chord.m_count = 2;
  chord.m_radius = 0.0f;
  chord.m_vertices = chord.m_buffer;
  b2DistanceInput in;
  in.proxyB = chord;  // re-pointed below: b2DistanceProxy holds a pointer into its own buffer
  in.transformA.SetIdentity();
  in.transformB.SetIdentity();
  in.useRadii = false;
  Pose a = from;
  for (int i = 1; i <= pieces; ++i) {
    const Pose b = arc_pose(from, v, omega, t * i / pieces);
    in.proxyB.m_buffer[0] = to_units(a.position());
    in.proxyB.m_buffer[1] = to_units(b.position());
    in.proxyB.m_vertices = in.proxyB.m_buffer;
    const b2AABB swept = box_of(in.proxyB.m_buffer[0], in.proxyB.m_buffer[1], disc + 1e-4f);
    for (const b2Fixture* f : swept_near_) {
      if (!overlaps(swept, f->GetAABB(0))) continue;  // cheap rejection before the exact distance
      in.proxyA.Set(f->GetShape(), 0);
      b2SimplexCache cache;
      cache.count = 0;
      b2DistanceOutput out;
      b2Distance(&out, &cache, &in);
      if (out.distance < disc + in.proxyA.m_radius) return true;
    }
    a = b;
  }
  *end = a;  // arc_pose(from, v, omega, *end_time): the arc's end, if *end_time is t
  *end_time = t * pieces / pieces;
  return false;
}

void World::put_back(const Pose& pose) {
  robot_->SetTransform(to_units(pose.position()), static_cast<float>(pose.heading));
  robot_->SetLinearVelocity({0.0f, 0.0f});
  robot_->SetAngularVelocity(0.0f);
  pose_ = pose;
  refresh_nearby();
}

bool World::step(double wheel_left, double wheel_right) {
  const double wl = std::clamp(wheel_left, -spec_.max_wheel, spec_.max_wheel);
  const double wr = std::clamp(wheel_right, -spec_.max_wheel, spec_.max_wheel);
  const double v = spec_.wheel_radius * (wl + wr) / 2.0;
  const double omega = spec_.wheel_radius * (wr - wl) / spec_.axle;
  const double dist_units = std::abs(v) * spec_.dt / kCmPerUnit;
  const int substeps = std::max({1, static_cast<int>(std::ceil(dist_units / kMaxSubstepTranslation)),
                                 static_cast<int>(std::ceil(std::abs(omega) * spec_.dt / kMaxSubstepRotation))});
  const double h = spec_.dt / substeps;
  const Pose start = pose_;
  Pose swept_end;
  double swept_time = -1.0;
  for (int i = 1; i <= substeps; ++i) {
    // (At time 0 the arc is at its start: the same position, and a heading that can differ only in the sign of a
    // zero, which no later position depends on.)
    const Pose from = i == 1 ? start : arc_pose(start, v, omega, h * (i - 1));
    // Free space: the exact arc, nothing for Box2D to resolve (its body is brought along when it matters).
    if (!sweep_collides(from, v, omega, h, &swept_end, &swept_time)) continue;
    // A contact in this substep: Box2D's body starts where the robot is and is driven toward the arc point;
    // its continuous (TOI) solver stops it at the wall.
    const Pose to = arc_pose(start, v, omega, h * i);
    const b2Vec2 here = to_units(from.position());
    robot_->SetTransform(here, static_cast<float>(from.heading));
    const b2Vec2 there = to_units(to.position());
    const float inv_h = static_cast<float>(1.0 / h);
    robot_->SetLinearVelocity({(there.x - here.x) * inv_h, (there.y - here.y) * inv_h});
    robot_->SetAngularVelocity(static_cast<float>(omega));
    world_->Step(static_cast<float>(h), 1, 1);
    const b2Vec2 p = robot_->GetPosition();
    pose_ = {p.x * kCmPerUnit, p.y * kCmPerUnit, wrap_angle(robot_->GetAngle())};
    robot_->SetLinearVelocity({0.0f, 0.0f});
    robot_->SetAngularVelocity(0.0f);
    refresh_nearby();
    return true;
  }
  // One substep swept from the start to time dt has computed this very arc_pose already (the common case).
  pose_ = substeps == 1 && swept_time == spec_.dt ? swept_end : arc_pose(start, v, omega, spec_.dt);
  refresh_nearby();
  return false;
}

void World::share_distance_field(std::shared_ptr<const mazes::SharedDistanceField> shared) {
  if (shared && (shared->radius() != spec_.radius || shared->touch_radius() != spec_.touch_radius)) {
    throw std::invalid_argument("share_distance_field: the field is of another robot's radius or touch radius");
  }
  shared_field_ = std::move(shared);
}

const mazes::DistanceField& World::distance_field() const {
  if (shared_field_) return shared_field_->get();
  if (!field_) field_ = std::make_unique<mazes::DistanceField>(maze_, spec_.radius, spec_.touch_radius);
  return *field_;
}

}  // namespace evonav::engine
