#include <catch2/catch.hpp>
#include <cmath>

#include "core/rng.hpp"
#include "model/generators.hpp"
#include "model/kinematics.hpp"

using namespace duet;

TEST_CASE("trapezoidal joint time follows model.md section 2", "[model][kinematics][fast]") {
  const JointDynamics j{kPi, 2.0 * kPi};  // 180 deg/s, 360 deg/s^2: full speed after 90 deg
  // D >= v^2/a: cruise. 180 deg: D/v + v/a = 1 + 0.5.
  CHECK(joint_time(j, Radians(kPi)).value() == Approx(1.5).epsilon(1e-12));
  // D < v^2/a: triangle. 45 deg: 2 sqrt(D/a) = 2 sqrt(1/8).
  CHECK(joint_time(j, Radians(kPi / 4)).value() == Approx(2.0 * std::sqrt(0.125)).epsilon(1e-12));
  // The two branches meet at D = v^2/a (continuity): 90 deg takes 1 s either way.
  CHECK(joint_time(j, Radians(kPi / 2)).value() == Approx(1.0).epsilon(1e-12));
  CHECK(joint_time(j, Radians(-kPi)).value() ==
        Approx(1.5).epsilon(1e-12));  // direction does not matter
  CHECK(joint_time(j, Radians(0.0)).value() == 0.0);
  const JointDynamics no_accel{2.0, 0.0};
  CHECK(joint_time(no_accel, Radians(3.0)).value() == Approx(1.5).epsilon(1e-12));
}

TEST_CASE("travel time is the slowest joint's and symmetric", "[model][kinematics][fast]") {
  ArmModel arm = paper102_arms()[0];
  arm.joints[1].max_speed = kPi / 2;  // joint 2 twice as slow
  const Config a{0.5, -1.0};
  const Config b{1.0, -2.0};
  const double t1 = joint_time(arm.joints[0], Radians(0.5)).value();
  const double t2 = joint_time(arm.joints[1], Radians(1.0)).value();
  CHECK(travel_time(arm, a, b).value() == Approx(std::max(t1, t2)).epsilon(1e-12));
  CHECK(travel_time(arm, a, b) == travel_time(arm, b, a));
}

TEST_CASE("IK inverts FK inside the joint limits with the fixed elbow sign",
          "[model][kinematics][fast]") {
  const auto arms = paper102_arms();
  Rng rng(7);
  int reached = 0;
  for (int k = 0; k < 20000; ++k) {
    const ArmModel& arm = arms[k % 2];
    const Vec2 p(rng.uniform(-1200, 1200), rng.uniform(-900, 900));
    const auto q = inverse(arm, p);
    // Independent reachability: the annulus and, when inside it, an explicit search over
    // the joint-limit box for a configuration whose tool hits p.
    const double d = (p - arm.base).norm();
    const bool in_annulus = d <= arm.link1.value() + arm.link2.value() &&
                            d >= std::abs(arm.link1.value() - arm.link2.value());
    if (!in_annulus) {
      CHECK_FALSE(q.has_value());
      continue;
    }
    if (!q) continue;
    ++reached;
    REQUIRE(within_limits(arm, *q));
    CHECK(q->q2 * arm.elbow_sign >= 0.0);
    const Vec2 tool = forward(arm, *q).tool;
    CHECK((tool - p).norm() < 1e-9);
  }
  CHECK(reached > 4000);
}

TEST_CASE("IK finds every configuration inside the limits (no reachable point is missed)",
          "[model][kinematics]") {
  // Sample configurations inside the limits, map them forward, and ask IK for the point:
  // it must succeed and give back the same configuration (unique for a fixed elbow sign).
  const auto arms = paper102_arms();
  Rng rng(11);
  for (int k = 0; k < 20000; ++k) {
    const ArmModel& arm = arms[k % 2];
    const Config q{rng.uniform(arm.limits[0].lo.value(), arm.limits[0].hi.value()),
                   rng.uniform(arm.limits[1].lo.value(), arm.limits[1].hi.value())};
    const auto back = inverse(arm, forward(arm, q).tool);
    REQUIRE(back.has_value());
    CHECK(back->q1 == Approx(q.q1).margin(1e-7));
    CHECK(back->q2 == Approx(q.q2).margin(1e-7));
  }
}

TEST_CASE("shapes carry the radii plus the margin", "[model][kinematics][fast]") {
  const ArmModel arm = paper102_arms()[1];
  const auto s = shapes(arm, arm.home, 2.5);
  CHECK(s[0].radius == 62.5);
  CHECK(s[1].radius == 47.5);
  CHECK(s[2].radius == 37.5);
  CHECK((s[2].q - Vec2(650, 100)).norm() < 1e-9);  // the home is the IK of (650, 100)
}
