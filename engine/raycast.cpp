#include "engine/raycast.hpp"

#include <algorithm>

namespace evonav::engine {

namespace {

class NearestHit final : public b2RayCastCallback {
 public:
  explicit NearestHit(const b2Body* skip) : skip_(skip) {}
  float ReportFixture(b2Fixture* f, const b2Vec2&, const b2Vec2&, float fraction) override {
    if (f->GetBody() == skip_) return -1.0f;  // ignore the robot, keep going
    nearest = std::min(nearest, fraction);
    return fraction;  // clip the ray to this hit
  }
  float nearest = 1.0f;

 private:
  const b2Body* skip_;
};

}  // namespace

// Segments and boxes are cast with the float operations of Box2D's own RayCast of a two-sided edge and of a polygon,
// in the same order on the same inputs, so the fractions are Box2D's to the bit (tests/test_world.cpp compares them
// over random rays, vertices and grazing rays included). What Box2D recomputes on every call is computed once: the
// edge's unit normal, direction and squared length, the ray's start in the walls' frame, and the terms that depend
// on the start only (the same for every ray of a fan). Circles, and any shape this does not cover, take Box2D's call.
RayShape::RayShape(const b2Fixture* f) : fixture(f), aabb(f->GetAABB(0)) {
  const b2Shape* shape = f->GetShape();
  if (shape->GetType() == b2Shape::e_edge) {
    const auto* e = static_cast<const b2EdgeShape*>(shape);
    if (e->m_oneSided) return;
    kind = Kind::edge;
    v1 = e->m_vertex1;
    r = e->m_vertex2 - e->m_vertex1;
    normal = b2Vec2(r.y, -r.x);
    normal.Normalize();
    rr = b2Dot(r, r);
  } else if (shape->GetType() == b2Shape::e_polygon && static_cast<const b2PolygonShape*>(shape)->m_count <= 8) {
    kind = Kind::polygon;
    polygon = static_cast<const b2PolygonShape*>(shape);
  }
}

// Inline: called for every nearby wall and fan of rays, the innermost loop of a control step.
inline void RayShape::cast(const RayFan& fan, float* best) const {
  if (!overlaps(fan.all, aabb)) return;
  switch (kind) {
    case Kind::edge: {
      if (rr == 0.0f) return;  // a point
      const float numerator = b2Dot(normal, v1 - fan.p1);
      for (int j = 0; j < fan.count; ++j) {
        if (!overlaps(fan.box[j], aabb)) continue;
        const float denominator = b2Dot(normal, fan.d[j]);
        if (denominator == 0.0f) continue;  // parallel
        const float t = numerator / denominator;
        if (t < 0.0f || fan.in[j].maxFraction < t || !(t < *best)) continue;
        const b2Vec2 q = fan.p1 + t * fan.d[j];
        const float along = b2Dot(q - v1, r) / rr;
        if (along < 0.0f || 1.0f < along) continue;
        *best = t;
      }
      return;
    }
    case Kind::polygon: {
      float numerators[8];
      for (int i = 0; i < polygon->m_count; ++i) {
        numerators[i] = b2Dot(polygon->m_normals[i], polygon->m_vertices[i] - fan.p1);
      }
      for (int j = 0; j < fan.count; ++j) {
        if (!overlaps(fan.box[j], aabb)) continue;
        const float lower = entry(numerators, fan.d[j], fan.in[j].maxFraction);
        if (lower >= 0.0f && lower < *best) *best = lower;
      }
      return;
    }
    case Kind::box2d: {
      for (int j = 0; j < fan.count; ++j) {
        b2RayCastOutput out;
        if (overlaps(fan.box[j], aabb) && fixture->RayCast(&out, fan.in[j], 0) && out.fraction < *best) {
          *best = out.fraction;
        }
      }
      return;
    }
  }
}

// The fraction where the ray p1 + t d (t in [0, max_fraction]) enters the polygon, -1 if it does not: the part of
// the ray inside every side's half-plane is [lower, upper], and a hit enters through a side.
inline float RayShape::entry(const float* numerators, b2Vec2 d, float max_fraction) const {
  float lower = 0.0f, upper = max_fraction;
  bool entered = false;
  for (int i = 0; i < polygon->m_count; ++i) {
    const float denominator = b2Dot(polygon->m_normals[i], d);
    if (denominator == 0.0f) {
      if (numerators[i] < 0.0f) return -1.0f;  // parallel to this side, outside it
    } else if (denominator < 0.0f && numerators[i] < lower * denominator) {
      lower = numerators[i] / denominator;
      entered = true;
    } else if (denominator > 0.0f && numerators[i] < upper * denominator) {
      upper = numerators[i] / denominator;
    }
    if (upper < lower) return -1.0f;
  }
  return entered ? lower : -1.0f;
}

namespace {

// The smallest fraction over the rays of `in` (at most RayFan::kMaxRays, all from in[0].p1) against `shapes` of the
// walls body placed at `walls` (1 if none is hit).
inline float nearest_of_rays(const b2Transform& walls, std::span<const RayShape* const> shapes,
                             const b2RayCastInput* in, int count) {
  const RayFan fan(walls, in, count);
  float best = 1.0f;
  for (const RayShape* shape : shapes) shape->cast(fan, &best);
  return best;
}

}  // namespace

// World's ray queries are defined here, beside the casts they call, so that the casts inline into them.
double World::near_ray_fraction(mazes::Vec2 a, mazes::Vec2 b) const {
  b2RayCastInput in;
  in.p1 = to_units(a);
  in.p2 = to_units(b);
  in.maxFraction = 1.0f;
  return nearest_of_rays(walls_->GetTransform(), nearby_shapes_, &in, 1);
}

double World::near_fan_fraction(mazes::Vec2 a, double c, double s, double length,
                                std::span<const mazes::Vec2> directions) const {
  // Every ray of the fan (and its box) lies within length of a: with no fixture near that square, each ray gives 1,
  // and the ends need not be computed.
  const b2Vec2 from = to_units(a);
  const float reach = static_cast<float>(length / kCmPerUnit) + 1e-3f;
  const b2AABB square{{from.x - reach, from.y - reach}, {from.x + reach, from.y + reach}};
  if (std::none_of(nearby_shapes_.begin(), nearby_shapes_.end(),
                   [&](const RayShape* f) { return overlaps(square, f->aabb); })) {
    return 1.0;
  }
  const auto end = [&](mazes::Vec2 d) { return a + length * mazes::Vec2{c * d.x - s * d.y, s * d.x + c * d.y}; };
  constexpr std::size_t kMaxRays = RayFan::kMaxRays;
  if (directions.size() > kMaxRays) {
    double nearest = 1.0;
    for (const auto& d : directions) {
      const b2RayCastInput one{from, to_units(end(d)), 1.0f};
      nearest = std::min<double>(nearest, nearest_of_rays(walls_->GetTransform(), nearby_shapes_, &one, 1));
    }
    return nearest;
  }
  b2RayCastInput in[kMaxRays];
  for (std::size_t r = 0; r < directions.size(); ++r) in[r] = {from, to_units(end(directions[r])), 1.0f};
  return nearest_of_rays(walls_->GetTransform(), nearby_shapes_, in, static_cast<int>(directions.size()));
}

double World::ray_fraction(mazes::Vec2 a, mazes::Vec2 b) const {
  NearestHit hit(robot_);
  world_->RayCast(&hit, to_units(a), to_units(b));
  return hit.nearest;
}

}  // namespace evonav::engine
