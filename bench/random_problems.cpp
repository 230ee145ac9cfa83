#include "bench/random_problems.hpp"

#include <algorithm>
#include <utility>
#include <vector>

namespace duet::bench {

TimedEventProblem random_timing_problem(Rng& rng, const RandomTimingSpec& spec) {
  auto duration = [&] {
    if (rng.chance(spec.zero_share)) return 0.0;
    if (spec.dyadic) return 0.25 * static_cast<double>(1 + rng.index(12));
    return rng.uniform(0.05, 3.0);
  };
  std::vector<double> a, b;
  for (int i = 0; i < spec.n; ++i) a.push_back(duration());
  for (int j = 0; j < spec.m; ++j) b.push_back(duration());
  TimedEventConflicts c;
  for (int i = 0; i <= spec.n; ++i)
    for (int j = 0; j <= spec.m; ++j) {
      if (i >= 1 && j >= 1 && rng.chance(spec.density)) c.op_op.push_back({i, j});
      if (j >= 1 && rng.chance(spec.density)) c.point_op.push_back({i, j});
      if (i >= 1 && rng.chance(spec.density)) c.op_point.push_back({i, j});
      const bool corner = (i == 0 && j == 0) || (i == spec.n && j == spec.m);
      if (rng.chance(spec.density) && (spec.end_conflicts || !corner))
        c.point_point.push_back({i, j});
    }
  return TimedEventProblem(std::move(a), std::move(b), std::move(c));
}

TimedEventProblem random_cell_like_problem(Rng& rng, int ops_per_arm, double threshold) {
  auto chain = [&](std::vector<double>& dur, std::vector<double>& op_depth,
                   std::vector<double>& pt_depth) {
    const double home = rng.uniform(0.0, 0.3);
    double d = home;
    pt_depth.push_back(d);
    for (int k = 0; k < ops_per_arm; ++k) {
      const bool last = k == ops_per_arm - 1;  // the last op is the move back home
      const bool move = k % 2 == 0 || last;
      const double next =
          last ? home : (move ? std::clamp(d + rng.uniform(-0.5, 0.6), 0.0, 1.0) : d);
      dur.push_back(move ? rng.uniform(0.2, 1.0) : 0.0);
      op_depth.push_back(std::max(d, next));
      d = next;
      pt_depth.push_back(d);
    }
  };
  std::vector<double> a, b, oa, ob, pa, pb;
  chain(a, oa, pa);
  chain(b, ob, pb);
  TimedEventConflicts c;
  const int n = ops_per_arm, m = ops_per_arm;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= m; ++j) {
      const auto I = static_cast<std::size_t>(i), J = static_cast<std::size_t>(j);
      if (i >= 1 && j >= 1 && oa[I - 1] + ob[J - 1] > threshold) c.op_op.push_back({i, j});
      if (j >= 1 && pa[I] + ob[J - 1] > threshold) c.point_op.push_back({i, j});
      if (i >= 1 && oa[I - 1] + pb[J] > threshold) c.op_point.push_back({i, j});
      if (pa[I] + pb[J] > threshold && !(i == n && j == m) && !(i == 0 && j == 0))
        c.point_point.push_back({i, j});
    }
  return TimedEventProblem(std::move(a), std::move(b), std::move(c));
}

Plan random_plan(const Instance& instance, Rng& rng) {
  Plan p(2);
  for (int task = 0; task < instance.num_tasks(); ++task) {
    const bool a = instance.nodes(0).node_of_task[static_cast<std::size_t>(task)] >= 0;
    const bool b = instance.nodes(1).node_of_task[static_cast<std::size_t>(task)] >= 0;
    p.tasks[a && b ? static_cast<std::size_t>(rng.index(2)) : (a ? 0u : 1u)].push_back(task);
  }
  for (auto& s : p.tasks) rng.shuffle(s.begin(), s.end());
  return p;
}

}  // namespace duet::bench
