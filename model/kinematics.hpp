#pragma once
// The 2R arm of model.md sections 1-2: forward and inverse kinematics, shapes, and the
// rest-to-rest trapezoidal travel time of a joint-interpolated move.
#include <array>
#include <optional>

#include "core/units.hpp"
#include "model/geometry.hpp"

namespace duet {

struct Interval {
  Radians lo;
  Radians hi;
  [[nodiscard]] bool contains(Radians q) const { return lo <= q && q <= hi; }
};

// Joint configuration (q1 from +x, q2 relative to link 1), radians.
struct Config {
  double q1 = 0.0;
  double q2 = 0.0;
  bool operator==(const Config&) const = default;
};

struct JointDynamics {
  double max_speed = 0.0;  // rad/s, > 0
  double max_accel = 0.0;  // rad/s^2; 0 means no acceleration limit
};

struct ArmModel {
  Vec2 base{0.0, 0.0};
  Millimetres link1{0.0};
  Millimetres link2{0.0};
  Millimetres base_radius{0.0};
  Millimetres link1_radius{0.0};
  Millimetres link2_radius{0.0};
  int elbow_sign = 1;  // +1: q2 > 0, -1: q2 < 0
  std::array<Interval, 2> limits{};
  std::array<JointDynamics, 2> joints{};
  Config home{};
};

struct ArmPose {
  Vec2 elbow;
  Vec2 tool;
};

ArmPose forward(const ArmModel& arm, const Config& q);

// The arm's three shapes (base disc, link 1, link 2) at q, each radius grown by `margin`.
std::array<Capsule, 3> shapes(const ArmModel& arm, const Config& q, double margin);

// Closed-form IK with the arm's elbow sign; angles shifted by multiples of 2 pi into the
// joint-limit intervals. Empty when the point is out of reach or outside the limits.
std::optional<Config> inverse(const ArmModel& arm, const Vec2& point);

bool within_limits(const ArmModel& arm, const Config& q);

// Minimum rest-to-rest time for one joint over angle `distance` (model.md section 2).
Seconds joint_time(const JointDynamics& joint, Radians distance);

// Travel time of the joint-interpolated move q -> q': the slowest joint decides.
Seconds travel_time(const ArmModel& arm, const Config& from, const Config& to);

}  // namespace duet
