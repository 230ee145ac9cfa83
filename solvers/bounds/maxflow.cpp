#include "solvers/bounds/maxflow.hpp"

#include <algorithm>
#include <limits>

namespace duet {

namespace {
constexpr double kTiny = 1e-12;  // residual capacities below this count as saturated
}

bool DenseMaxFlow::bfs(int s, int t) {
  level_.assign(static_cast<std::size_t>(n_), -1);
  std::vector<int> queue{s};
  level_[static_cast<std::size_t>(s)] = 0;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int v = queue[head];
    for (int w = 0; w < n_; ++w) {
      if (level_[static_cast<std::size_t>(w)] >= 0) continue;
      if (cap_[idx(v, w)] - flow_[idx(v, w)] > kTiny) {
        level_[static_cast<std::size_t>(w)] = level_[static_cast<std::size_t>(v)] + 1;
        queue.push_back(w);
      }
    }
  }
  return level_[static_cast<std::size_t>(t)] >= 0;
}

double DenseMaxFlow::dfs(int v, int t, double f) {
  if (v == t) return f;
  for (int& w = next_[static_cast<std::size_t>(v)]; w < n_; ++w) {
    const double residual = cap_[idx(v, w)] - flow_[idx(v, w)];
    if (residual <= kTiny ||
        level_[static_cast<std::size_t>(w)] != level_[static_cast<std::size_t>(v)] + 1)
      continue;
    const double pushed = dfs(w, t, std::min(f, residual));
    if (pushed > kTiny) {
      flow_[idx(v, w)] += pushed;
      flow_[idx(w, v)] -= pushed;
      return pushed;
    }
  }
  return 0.0;
}

double DenseMaxFlow::solve(int s, int t) {
  flow_.assign(cap_.size(), 0.0);
  double total = 0.0;
  while (bfs(s, t)) {
    next_.assign(static_cast<std::size_t>(n_), 0);
    for (;;) {
      const double f = dfs(s, t, std::numeric_limits<double>::infinity());
      if (f <= kTiny) break;
      total += f;
    }
  }
  // After the last BFS failed, level_ >= 0 marks exactly the residual-reachable nodes.
  reach_.assign(static_cast<std::size_t>(n_), 0);
  for (int v = 0; v < n_; ++v)
    reach_[static_cast<std::size_t>(v)] = level_[static_cast<std::size_t>(v)] >= 0;
  return total;
}

}  // namespace duet
