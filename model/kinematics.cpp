#include "model/kinematics.hpp"

#include <cmath>

namespace duet {

ArmPose forward(const ArmModel& arm, const Config& q) {
  const Vec2 elbow = arm.base + arm.link1.value() * Vec2(std::cos(q.q1), std::sin(q.q1));
  const double a2 = q.q1 + q.q2;
  return {elbow, elbow + arm.link2.value() * Vec2(std::cos(a2), std::sin(a2))};
}

std::array<Capsule, 3> shapes(const ArmModel& arm, const Config& q, double margin) {
  const ArmPose p = forward(arm, q);
  return {Capsule{arm.base, arm.base, arm.base_radius.value() + margin},
          Capsule{arm.base, p.elbow, arm.link1_radius.value() + margin},
          Capsule{p.elbow, p.tool, arm.link2_radius.value() + margin}};
}

namespace {
// Shifts q by a multiple of 2 pi into [lo, hi] if possible.
std::optional<double> wrap_into(double q, const Interval& limits) {
  const double two_pi = 2.0 * kPi;
  const double k = std::ceil((limits.lo.value() - q) / two_pi);
  const double shifted = q + k * two_pi;
  if (shifted <= limits.hi.value()) return shifted;
  return std::nullopt;
}
}  // namespace

std::optional<Config> inverse(const ArmModel& arm, const Vec2& point) {
  const double l1 = arm.link1.value();
  const double l2 = arm.link2.value();
  const Vec2 d = point - arm.base;
  const double c2 = (d.squaredNorm() - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
  if (!(std::abs(c2) <= 1.0)) return std::nullopt;
  const double q2 = arm.elbow_sign * std::acos(c2);
  const double q1 =
      std::atan2(d.y(), d.x()) - std::atan2(l2 * std::sin(q2), l1 + l2 * std::cos(q2));
  const auto w1 = wrap_into(q1, arm.limits[0]);
  const auto w2 = wrap_into(q2, arm.limits[1]);
  if (!w1 || !w2) return std::nullopt;
  return Config{*w1, *w2};
}

bool within_limits(const ArmModel& arm, const Config& q) {
  return arm.limits[0].contains(Radians(q.q1)) && arm.limits[1].contains(Radians(q.q2));
}

Seconds joint_time(const JointDynamics& joint, Radians distance) {
  const double dist = std::abs(distance.value());
  const double v = joint.max_speed;
  const double a = joint.max_accel;
  if (a <= 0.0) return Seconds(dist / v);
  if (dist >= v * v / a) return Seconds(dist / v + v / a);
  return Seconds(2.0 * std::sqrt(dist / a));
}

Seconds travel_time(const ArmModel& arm, const Config& from, const Config& to) {
  return std::max(joint_time(arm.joints[0], Radians(to.q1 - from.q1)),
                  joint_time(arm.joints[1], Radians(to.q2 - from.q2)));
}

}  // namespace duet
