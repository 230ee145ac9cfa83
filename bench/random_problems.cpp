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

MultiChainProblem random_multi_chain_problem(Rng& rng, const RandomMultiChainSpec& spec) {
  auto duration = [&] {
    if (rng.chance(spec.zero_share)) return 0.0;
    if (spec.dyadic) return 0.25 * static_cast<double>(1 + rng.index(12));
    return rng.uniform(0.05, 3.0);
  };
  std::vector<std::vector<double>> chains(static_cast<std::size_t>(spec.chains));
  for (auto& c : chains) {
    const int n = spec.min_ops + rng.index(spec.max_ops - spec.min_ops + 1);
    for (int i = 0; i < n; ++i) c.push_back(duration());
  }
  std::vector<ChainConflicts> conflicts;
  for (int k = 0; k < spec.chains; ++k)
    for (int l = k + 1; l < spec.chains; ++l) {
      if (!rng.chance(spec.pair_share)) continue;
      const int n = static_cast<int>(chains[static_cast<std::size_t>(k)].size());
      const int m = static_cast<int>(chains[static_cast<std::size_t>(l)].size());
      TimedEventConflicts c;
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= m; ++j) {
          if (i >= 1 && j >= 1 && rng.chance(spec.density)) c.op_op.push_back({i, j});
          if (j >= 1 && rng.chance(spec.density)) c.point_op.push_back({i, j});
          if (i >= 1 && rng.chance(spec.density)) c.op_point.push_back({i, j});
          const bool corner = (i == 0 && j == 0) || (i == n && j == m);
          if (rng.chance(spec.density) && (spec.end_conflicts || !corner))
            c.point_point.push_back({i, j});
        }
      conflicts.push_back({k, l, std::move(c)});
    }
  return MultiChainProblem(std::move(chains), std::move(conflicts));
}

MultiChainProblem random_cell_like_multi_chain(Rng& rng, int chains, int ops_per_chain,
                                               double threshold) {
  struct Chain {
    std::vector<double> dur, op_depth, pt_depth;
  };
  std::vector<Chain> arms(static_cast<std::size_t>(chains));
  for (Chain& c : arms) {
    const double home = rng.uniform(0.0, 0.3);
    double d = home;
    c.pt_depth.push_back(d);
    for (int k = 0; k < ops_per_chain; ++k) {
      const bool last = k == ops_per_chain - 1;  // the last op is the move back home
      const bool move = k % 2 == 0 || last;
      const double next =
          last ? home : (move ? std::clamp(d + rng.uniform(-0.6, 0.45), 0.0, 1.0) : d);
      c.dur.push_back(move ? rng.uniform(0.2, 1.0) : 0.0);
      c.op_depth.push_back(std::max(d, next));
      d = next;
      c.pt_depth.push_back(d);
    }
  }
  std::vector<ChainConflicts> conflicts;
  const int n = ops_per_chain;
  for (int k = 0; k < chains; ++k)
    for (int l = k + 1; l < chains; ++l) {
      const Chain& a = arms[static_cast<std::size_t>(k)];
      const Chain& b = arms[static_cast<std::size_t>(l)];
      const double t = threshold + (l - k > 1 ? 0.3 : 0.0);
      TimedEventConflicts c;
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
          const auto I = static_cast<std::size_t>(i), J = static_cast<std::size_t>(j);
          if (i >= 1 && j >= 1 && a.op_depth[I - 1] + b.op_depth[J - 1] > t)
            c.op_op.push_back({i, j});
          if (j >= 1 && a.pt_depth[I] + b.op_depth[J - 1] > t) c.point_op.push_back({i, j});
          if (i >= 1 && a.op_depth[I - 1] + b.pt_depth[J] > t) c.op_point.push_back({i, j});
          if (a.pt_depth[I] + b.pt_depth[J] > t && !(i == n && j == n) && !(i == 0 && j == 0))
            c.point_point.push_back({i, j});
        }
      conflicts.push_back({k, l, std::move(c)});
    }
  std::vector<std::vector<double>> durations;
  for (Chain& c : arms) durations.push_back(std::move(c.dur));
  return MultiChainProblem(std::move(durations), std::move(conflicts));
}

Plan random_plan(const Instance& instance, Rng& rng) {
  Plan p(instance.num_arms());
  for (int task = 0; task < instance.num_tasks(); ++task) {
    std::vector<int> arms;  // the arms that serve it; two arms: as the two-arm draws always were
    for (int a = 0; a < instance.num_arms(); ++a)
      if (instance.serves(a, task)) arms.push_back(a);
    const int pick = arms.size() > 1 ? rng.index(static_cast<int>(arms.size())) : 0;
    p.tasks[static_cast<std::size_t>(arms[static_cast<std::size_t>(pick)])].push_back(task);
  }
  for (auto& s : p.tasks) rng.shuffle(s.begin(), s.end());
  return p;
}

}  // namespace duet::bench
