#include "solvers/bounds/lagrangian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace duet {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One evaluation of the Lagrangian function at pi: its value (a valid bound on the summed
// travel), the rounding margin to subtract from it, and the degrees of the minimizer.
struct Evaluation {
  double value = -kInf;
  double margin = 0.0;
  std::vector<int> degree;
};

class Lagrangian {
 public:
  explicit Lagrangian(const RoutingProblem& p) : n_(p.num_tasks()), K_(p.num_vehicles()) {
    const auto n = static_cast<std::size_t>(n_);
    cost_.assign(n * n, kInf);
    depot_.assign(n, kInf);
    for (int k = 0; k < K_; ++k)
      for (int a = 0; a < n_; ++a) {
        if (!p.eligible(k, a)) continue;
        // Both directions: the model allows a matrix asymmetric up to its tolerance, and a
        // tour may drive an edge either way.
        depot_[static_cast<std::size_t>(a)] = std::min(
            {depot_[static_cast<std::size_t>(a)], p.travel(k, 0, a + 1), p.travel(k, a + 1, 0)});
        for (int b = a + 1; b < n_; ++b) {
          if (!p.eligible(k, b)) continue;
          double& c = cost_[static_cast<std::size_t>(a) * n + static_cast<std::size_t>(b)];
          c = std::min({c, p.travel(k, a + 1, b + 1), p.travel(k, b + 1, a + 1)});
          cost_[static_cast<std::size_t>(b) * n + static_cast<std::size_t>(a)] = c;
        }
      }
  }

  Evaluation evaluate(const std::vector<double>& pi) const {
    const auto n = static_cast<std::size_t>(n_);
    Evaluation e;
    e.degree.assign(n, 0);
    // Prim on the tasks, costs c + pi_a + pi_b; an infinite key starts a new component.
    std::vector<double> key(n, kInf);
    std::vector<int> parent(n, -1);
    std::vector<char> done(n, 0);
    struct Edge {
      double w;
      int a, b;
    };
    std::vector<Edge> forest;
    forest.reserve(n);
    int components = 0;
    double abs_sum = 0.0;
    for (std::size_t step = 0; step < n; ++step) {
      std::size_t v = n;
      for (std::size_t u = 0; u < n; ++u)
        if (!done[u] && (v == n || key[u] < key[v])) v = u;
      done[v] = 1;
      if (parent[v] < 0)
        ++components;
      else
        forest.push_back({key[v], parent[v], static_cast<int>(v)});
      const double* row = &cost_[v * n];
      for (std::size_t u = 0; u < n; ++u) {
        if (done[u] || row[u] == kInf) continue;
        const double w = row[u] + pi[v] + pi[u];
        if (w < key[u]) {
          key[u] = w;
          parent[u] = static_cast<int>(v);
        }
      }
    }
    // r components need the r - components heaviest forest edges removed, and r tasks
    // whose depot edges (each taken twice) are the cheapest.
    std::sort(forest.begin(), forest.end(), [](const Edge& x, const Edge& y) { return x.w > y.w; });
    double forest_cost = 0.0;
    for (const Edge& edge : forest) {
      forest_cost += edge.w;
      abs_sum += std::abs(edge.w);
    }
    std::vector<std::pair<double, int>> depot;
    depot.reserve(n);
    for (std::size_t b = 0; b < n; ++b)
      if (depot_[b] < kInf) depot.push_back({depot_[b] + pi[b], static_cast<int>(b)});
    std::sort(depot.begin(), depot.end());
    const double pi_sum = std::accumulate(pi.begin(), pi.end(), 0.0);
    double pi_abs = 0.0;
    for (double x : pi) pi_abs += std::abs(x);

    int best_r = -1;
    double removed = 0.0, depot_sum = 0.0;
    for (int r = 1; r <= std::min(K_, n_); ++r) {
      if (static_cast<std::size_t>(r) > depot.size()) break;
      depot_sum += depot[static_cast<std::size_t>(r - 1)].first;
      abs_sum += 2.0 * std::abs(depot[static_cast<std::size_t>(r - 1)].first);
      if (r < components) continue;
      if (r > components) removed += forest[static_cast<std::size_t>(r - components - 1)].w;
      const double value = forest_cost - removed + 2.0 * depot_sum - 2.0 * pi_sum;
      if (value < e.value || best_r < 0) {
        e.value = value;
        best_r = r;
      }
    }
    if (best_r < 0) {  // no r is possible: cannot happen for a valid problem; no bound
      e.value = -kInf;
      return e;
    }
    for (std::size_t i = static_cast<std::size_t>(best_r - components); i < forest.size(); ++i) {
      ++e.degree[static_cast<std::size_t>(forest[i].a)];
      ++e.degree[static_cast<std::size_t>(forest[i].b)];
    }
    for (int i = 0; i < best_r; ++i)
      e.degree[static_cast<std::size_t>(depot[static_cast<std::size_t>(i)].second)] += 2;
    // Each of the O(n) terms carries a relative rounding error below n * 2^-52; 1e-9 of the
    // magnitudes involved covers it for any n this code can hold in memory.
    e.margin = 1e-9 * (abs_sum + 2.0 * pi_abs);
    return e;
  }

 private:
  int n_, K_;
  std::vector<double> cost_;   // n x n, task-task
  std::vector<double> depot_;  // per task
};

}  // namespace

LagrangianResult lagrangian_bound(const RoutingProblem& p, double sum_upper,
                                  const LagrangianOptions& options, const Termination& stop) {
  LagrangianResult result;
  const int n = p.num_tasks(), K = p.num_vehicles();
  double work = 0.0;
  for (int t = 0; t < n; ++t) work += p.work(t);
  if (n == 0) return result;
  if (stop.should_stop()) {
    result.stopped = true;
    return result;
  }
  const Lagrangian lagrangian(p);
  std::vector<double> pi(static_cast<std::size_t>(n), 0.0);
  double best = -kInf, mu = options.initial_step;
  int since = 0;
  const double target = sum_upper - work;
  for (int it = 0; it < options.max_iterations; ++it) {
    if (stop.should_stop()) {
      result.stopped = true;
      break;
    }
    const Evaluation e = lagrangian.evaluate(pi);
    ++result.iterations;
    if (e.value == -kInf) break;
    const double safe = e.value - e.margin;
    if (best == -kInf || safe > best + 1e-12 * std::max(1.0, std::abs(best))) {
      best = safe;
      since = 0;
    } else if (++since >= options.patience) {
      mu /= 2;
      since = 0;
    }
    double norm2 = 0.0;
    for (int d : e.degree) norm2 += static_cast<double>((d - 2) * (d - 2));
    if (norm2 == 0.0 || mu < 1e-6) break;  // every task of degree 2: the bound is attained
    const double t =
        mu * std::max(target - e.value, 1e-6 * std::max(1.0, std::abs(target))) / norm2;
    for (std::size_t i = 0; i < pi.size(); ++i) pi[i] += t * static_cast<double>(e.degree[i] - 2);
  }
  if (best == -kInf) return result;
  result.sum_bound = std::max(0.0, best);
  // The work's sum and the division round too: a relative hair off, as the round trip bound.
  result.bound = (result.sum_bound + work) / static_cast<double>(K) * (1.0 - 1e-12);
  return result;
}

}  // namespace duet
