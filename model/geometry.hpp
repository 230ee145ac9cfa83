#pragma once
// Planar primitives of the shadow-space model: points, segments, capsules.
#include <Eigen/Core>
#include <algorithm>

namespace duet {

using Vec2 = Eigen::Vector2d;

// Distance from point p to segment [a, b].
double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b);

// Distance between segments [a, b] and [c, d] (0 when they cross or touch).
double segment_distance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

// A capsule: all points within `radius` of the segment [p, q]; a disc when p == q.
struct Capsule {
  Vec2 p;
  Vec2 q;
  double radius;
};

// Signed clearance between two capsules: > 0 apart, <= 0 touching or overlapping.
inline double clearance(const Capsule& a, const Capsule& b) {
  return segment_distance(a.p, a.q, b.p, b.q) - a.radius - b.radius;
}

// Axis-aligned box; empty() until a point is added.
struct Box {
  double xmin = 1e300, ymin = 1e300, xmax = -1e300, ymax = -1e300;
  void add(const Vec2& p, double r) {
    xmin = std::min(xmin, p.x() - r);
    ymin = std::min(ymin, p.y() - r);
    xmax = std::max(xmax, p.x() + r);
    ymax = std::max(ymax, p.y() + r);
  }
  void add(const Box& b) {
    xmin = std::min(xmin, b.xmin);
    ymin = std::min(ymin, b.ymin);
    xmax = std::max(xmax, b.xmax);
    ymax = std::max(ymax, b.ymax);
  }
  [[nodiscard]] bool overlaps(const Box& b) const {
    return xmin <= b.xmax && b.xmin <= xmax && ymin <= b.ymax && b.ymin <= ymax;
  }
};

}  // namespace duet
