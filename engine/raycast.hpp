// Ray casts against a World's walls (engine/ only: these types are Box2D's).
//
// The IR rays are most of a control step, so segments and boxes are cast here with the float operations of Box2D's
// own RayCast, to the bit, and what Box2D recomputes on every call is computed once per wall or per fan of rays.
#pragma once

#include "engine/world.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <span>

namespace evonav::engine {

inline b2Vec2 to_units(mazes::Vec2 p) {
  return {static_cast<float>(p.x / kCmPerUnit), static_cast<float>(p.y / kCmPerUnit)};
}

inline bool overlaps(const b2AABB& a, const b2AABB& b) {
  return a.lowerBound.x <= b.upperBound.x && b.lowerBound.x <= a.upperBound.x && a.lowerBound.y <= b.upperBound.y &&
         b.lowerBound.y <= a.upperBound.y;
}

inline b2AABB box_of(b2Vec2 a, b2Vec2 b, float margin) {
  b2AABB box;
  box.lowerBound = {std::min(a.x, b.x) - margin, std::min(a.y, b.y) - margin};
  box.upperBound = {std::max(a.x, b.x) + margin, std::max(a.y, b.y) + margin};
  return box;
}

constexpr float kRayBoxMargin = 1e-4f;

// Up to 16 rays from one point, for RayShape::cast.
struct RayFan {
  static constexpr int kMaxRays = 16;
  const b2RayCastInput* in = nullptr;  // the rays as Box2D takes them, all from in[0].p1, max fraction 1
  int count = 0;
  b2Vec2 p1;             // the start in the walls' frame, as Box2D's RayCast computes it
  b2Vec2 d[kMaxRays];    // each ray's p2 - p1 in that frame
  b2AABB box[kMaxRays];  // each ray's box in the world (the cheap rejection before the exact cast)
  // The union of the boxes (subtracting or adding the margin is monotonic, so it is the box of the end points
  // with the margin): a fixture that misses it misses every ray.
  b2AABB all;

  RayFan(const b2Transform& xf, const b2RayCastInput* rays, int n) : in(rays), count(n) {
    p1 = b2MulT(xf.q, rays[0].p1 - xf.p);
    all = {rays[0].p1, rays[0].p1};
    for (int j = 0; j < n; ++j) {
      d[j] = b2MulT(xf.q, rays[j].p2 - xf.p) - p1;
      box[j] = box_of(rays[j].p1, rays[j].p2, kRayBoxMargin);
      all.lowerBound = b2Min(all.lowerBound, rays[j].p2);
      all.upperBound = b2Max(all.upperBound, rays[j].p2);
    }
    all.lowerBound -= b2Vec2(kRayBoxMargin, kRayBoxMargin);
    all.upperBound += b2Vec2(kRayBoxMargin, kRayBoxMargin);
  }
};

// A wall fixture prepared for the IR ray casts (edges and boxes cast to Box2D's bit; others take Box2D's call).
struct RayShape {
  enum class Kind { edge, polygon, box2d } kind = Kind::box2d;
  const b2Fixture* fixture = nullptr;
  b2AABB aabb{};               // the fixture's, fixed for a static wall
  b2AABB fat{};                // its box in Box2D's tree (aabb widened by b2_aabbExtension), which queries test
  b2Vec2 v1{}, r{}, normal{};  // edge: first vertex, v2 - v1, right-hand unit normal (as b2Vec2::Normalize)
  float rr = 0.0f;             // edge: dot(r, r)
  const b2PolygonShape* polygon = nullptr;

  explicit RayShape(const b2Fixture* f);

  // *best becomes the smaller of itself and the fraction of each ray's first hit of this shape.
  void cast(const RayFan& fan, float* best) const;

 private:
  // The fraction where the ray p1 + t d (t in [0, max_fraction]) enters the polygon, -1 if it does not.
  float entry(const float* numerators, b2Vec2 d, float max_fraction) const;
};

}  // namespace evonav::engine
