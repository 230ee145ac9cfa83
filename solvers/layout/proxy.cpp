#include "solvers/layout/proxy.hpp"

#include <chrono>
#include <cmath>

#include "model/relaxation.hpp"
#include "solvers/bounds/heuristic.hpp"

namespace duet {
namespace {

// Distance of angle q (any multiple of 2 pi) to the interval [lo, hi] (width <= 2 pi).
double angle_distance(double q, double lo, double hi) {
  const double two_pi = 2.0 * kPi;
  const double shifted = q + std::ceil((lo - q) / two_pi) * two_pi;  // in [lo, lo + 2 pi)
  if (shifted <= hi) return 0.0;
  return std::min(shifted - hi, lo + two_pi - shifted);
}

// How far arm `arm` (at `base`, turned by `mount`) is from reaching `point` within its limits.
double reach_excess(const ArmModel& arm, const Vec2& base, double mount, const Vec2& point) {
  const double l1 = arm.link1.value(), l2 = arm.link2.value();
  const Vec2 d = point - base;
  const double c2 = (d.squaredNorm() - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
  const double excess = std::max(0.0, std::abs(c2) - 1.0);
  const double c = std::clamp(c2, -1.0, 1.0);
  const double q2 = arm.elbow_sign * std::acos(c);
  const double q1 =
      std::atan2(d.y(), d.x()) - std::atan2(l2 * std::sin(q2), l1 + l2 * std::cos(q2));
  return excess +
         angle_distance(q1, arm.limits[0].lo.value() + mount, arm.limits[0].hi.value() + mount) +
         angle_distance(q2, arm.limits[1].lo.value(), arm.limits[1].hi.value());
}

// layout_violation; with `first_only`, returned as soon as it is positive (the reach check).
double violation(const Instance& today, const LayoutSpace& space, const std::vector<double>& x,
                 bool first_only) {
  const Placement p = space.placement(x);
  double total = 0.0;
  for (const Task& t : today.tasks()) {
    const Vec2 point = p.task_point(t.point);
    double best = std::numeric_limits<double>::infinity();
    for (int a = 0; a < today.num_arms(); ++a)
      if (t.allowed[a])
        best = std::min(best, reach_excess(today.arm(a), p.base[a], p.mount[a].value(), point));
    total += best;
    if (first_only && total > 0.0) return total;
  }
  for (int a = 0; a < today.num_arms(); ++a)
    for (int b = a + 1; b < today.num_arms(); ++b) {
      const double sep = today.arm(a).base_radius.value() + today.arm(b).base_radius.value() +
                         2.0 * today.safety_margin().value();
      total += std::max(0.0, (sep - (p.base[a] - p.base[b]).norm()) / sep);
    }
  return total;
}

}  // namespace

double layout_violation(const Instance& today, const LayoutSpace& space,
                        const std::vector<double>& x) {
  return violation(today, space, x, false);
}

bool layout_reaches(const Instance& today, const LayoutSpace& space, const std::vector<double>& x) {
  return violation(today, space, x, true) <= 0.0;
}

int unservable_tasks(const Instance& cell) {
  int count = 0;
  const double m = cell.safety_margin().value();
  for (int t = 0; t < cell.num_tasks(); ++t) {
    bool servable = false;
    for (int a = 0; a < cell.num_arms() && !servable; ++a) {
      if (!cell.serves(a, t)) continue;
      const int node = cell.nodes(a).node_of_task[static_cast<std::size_t>(t)];
      bool clear = true;
      for (int b = 0; b < cell.num_arms(); ++b) {
        if (b == a) continue;
        const ArmModel& other = cell.arm(b);
        const Capsule other_base{other.base, other.base, other.base_radius.value() + m};
        for (const Capsule& c : shapes(cell.arm(a), cell.nodes(a).config[node], m))
          clear = clear && clearance(c, other_base) > 0.0;
      }
      servable = clear;
    }
    count += servable ? 0 : 1;
  }
  return count;
}

double tours_busy_time(const Instance& cell, const std::vector<std::vector<int>>& tours) {
  double worst = 0.0;
  for (int a = 0; a < cell.num_arms(); ++a) {
    const ArmNodes& nodes = cell.nodes(a);
    double busy = 0.0;
    int at = 0;
    for (int task : tours[a]) {
      const int node = nodes.node_of_task[static_cast<std::size_t>(task)];
      if (node < 0) return std::numeric_limits<double>::infinity();
      busy += nodes.travel_time(at, node).value() + cell.tasks()[task].work.value();
      at = node;
    }
    if (!tours[a].empty()) busy += nodes.travel_time(at, 0).value();
    worst = std::max(worst, busy);
  }
  return worst;
}

LayoutProxy::LayoutProxy(const Instance& today, const LayoutSpace& space,
                         const ProxyOptions& options, const Termination& stop)
    : instance_(&today), space_(&space), options_(options) {
  today_ = evaluate(space.today(), stop);
  const ProxyValue& v = today_;
  // Twice today's value; when today's layout is itself infeasible (a task it cannot serve),
  // twice a bound on every feasible proxy instead, so that feasibility comes first: a tour
  // makes n + 1 moves, none longer than its slower joint crossing its whole limit range.
  double bound = 0.0;
  for (const Task& t : today.tasks()) bound += t.work.value();
  double longest = 0.0;
  for (int a = 0; a < today.num_arms(); ++a)
    for (int j = 0; j < 2; ++j)
      longest = std::max(longest, joint_time(today.arm(a).joints[j],
                                             today.arm(a).limits[j].hi - today.arm(a).limits[j].lo)
                                      .value());
  bound += static_cast<double>(today.num_tasks() + 1) * longest;
  penalty_ = 2.0 * (v.feasible ? v.value : bound);
  evaluations_ = 0;
  seconds_ = 0.0;
}

ProxyValue LayoutProxy::evaluate(const std::vector<double>& x, const Termination& stop) const {
  const auto t0 = std::chrono::steady_clock::now();
  ++evaluations_;
  ProxyValue out;
  out.violation = layout_violation(*instance_, *space_, x);
  if (out.violation <= 0.0) {
    try {
      const Instance cell = apply_layout(*instance_, *space_, x);
      const int unservable = unservable_tasks(cell);
      if (unservable > 0) {
        out.violation = unservable;
      } else {
        const RoutingProblem problem = relaxation_of(cell);
        const HeuristicResult h =
            solve_heuristic(problem, {options_.seed, options_.iterations}, stop);
        out.feasible = true;
        out.value = h.evaluation.makespan;
        out.tours = h.solution.tours;
      }
    } catch (const InputError&) {  // homes that collide, limits beyond +-720 degrees
      out.violation = 1.0;
    }
  }
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace duet
