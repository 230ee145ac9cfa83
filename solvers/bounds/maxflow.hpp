#pragma once
// Dinic's max-flow on a small dense graph (the GSEC support graphs have at most a few
// hundred nodes); used for exact subtour separation, not as an LP solver.
#include <vector>

namespace duet {

class DenseMaxFlow {
 public:
  explicit DenseMaxFlow(int n) : n_(n), cap_(static_cast<std::size_t>(n) * n, 0.0) {}
  // Undirected edge: capacity c in both directions.
  void add_undirected(int a, int b, double c) {
    cap_[idx(a, b)] += c;
    cap_[idx(b, a)] += c;
  }
  // Directed edge a -> b of capacity c.
  void add_directed(int a, int b, double c) { cap_[idx(a, b)] += c; }
  // Max flow from s to t; afterwards source_side() is the set reachable from s in the
  // residual graph (the s-side of a minimum cut).
  double solve(int s, int t);
  [[nodiscard]] const std::vector<char>& source_side() const { return reach_; }

 private:
  [[nodiscard]] std::size_t idx(int a, int b) const {
    return static_cast<std::size_t>(a) * static_cast<std::size_t>(n_) + static_cast<std::size_t>(b);
  }
  bool bfs(int s, int t);
  double dfs(int v, int t, double f);

  int n_;
  std::vector<double> cap_;   // original capacities
  std::vector<double> flow_;  // flow on (a,b), antisymmetric
  std::vector<int> level_, next_;
  std::vector<char> reach_;
};

}  // namespace duet
