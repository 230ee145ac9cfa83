#pragma once
// Random timed-event problems for the tests and the benchmark (deterministic given the Rng).
#include <algorithm>

#include "model/rng.hpp"
#include "model/timed_event.hpp"

namespace duet {

struct RandomTimingSpec {
  int n = 5, m = 5;
  double density = 0.2;       // probability that a given (i, j) pair of a kind conflicts
  double zero_share = 0.2;    // probability that a duration is exactly 0
  bool dyadic = false;        // durations in {0.25, 0.5, ..., 3}: exact sums, many exact ties
  bool end_conflicts = true;  // allow point-point conflicts at (0, 0) and (n, m)
};

inline TimedEventProblem random_timing_problem(Rng& rng, const RandomTimingSpec& spec) {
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

// A cell-like problem: moves alternate with zero-duration work ops; every state of each arm has a
// depth into the shared middle of the cell (a random walk in [0, 1]) and two states conflict when
// both are deep enough. Points take the depth of the pose they stand at (the end of the move
// into them), so conflicts come in the clustered blocks a real cell shows.
inline TimedEventProblem random_cell_like_problem(Rng& rng, int ops_per_arm,
                                                  double threshold = 1.5) {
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

}  // namespace duet
