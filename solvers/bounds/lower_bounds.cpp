#include "solvers/bounds/lower_bounds.hpp"

#include <OsiClpSolverInterface.hpp>
#include <OsiRowCut.hpp>

#include <algorithm>
#include <limits>
#include <optional>
#include <vector>

#include "solvers/bounds/formulation.hpp"
#include "solvers/bounds/shortest_paths.hpp"
#include "solvers/common/coin_stop.hpp"

namespace duet {

namespace {

// Undirected edge length of vehicle k (the formulation's cost).
double edge(const RoutingProblem& p, int k, int a, int b) {
  return std::min(p.travel(k, a, b), p.travel(k, b, a));
}

// All-pairs shortest paths of vehicle k over depot + all tasks, row-major; nullopt when `stop`
// fires first (O(n^3): a large problem may not get through it).
std::optional<std::vector<double>> closure(const RoutingProblem& p, int k,
                                           const Termination& stop) {
  const auto m = static_cast<std::size_t>(p.num_tasks() + 1);
  std::vector<double> d(m * m, 0.0);
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = 0; b < m; ++b)
      if (a != b) d[a * m + b] = edge(p, k, static_cast<int>(a), static_cast<int>(b));
  if (!close_shortest_paths(d, m, stop)) return std::nullopt;
  return d;
}

// Shortest paths of vehicle k from its depot to every node: all the round-trip bound needs of
// the closure.
std::vector<double> from_depot(const RoutingProblem& p, int k) {
  return dense_shortest_paths(p.num_tasks() + 1, 0, [&](int u, int v) { return edge(p, k, u, v); });
}

void quiet(OsiClpSolverInterface& si) {
  si.messageHandler()->setLogLevel(0);
  si.getModelPtr()->messageHandler()->setLogLevel(0);
  si.setHintParam(OsiDoReducePrint, true, OsiHintTry);
}

}  // namespace

double round_trip_bound(const RoutingProblem& p) {
  const int K = p.num_vehicles(), n = p.num_tasks();
  std::vector<std::vector<double>> sp;
  for (int k = 0; k < K; ++k) {
    if (k > 0 && p.identical())
      sp.push_back(sp.front());
    else
      sp.push_back(from_depot(p, k));
  }
  double bound = 0.0;
  for (int t = 0; t < n; ++t) {
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k < K; ++k)
      if (p.eligible(k, t))
        best =
            std::min(best, 2.0 * sp[static_cast<std::size_t>(k)][static_cast<std::size_t>(t + 1)]);
    bound = std::max(bound, best + p.work(t));
  }
  // The shortest paths are summed in floating point; take off a relative hair for rounding.
  return bound * (1.0 - 1e-12);
}

double dedicated_tasks_bound(const RoutingProblem& p, const Termination& stop) {
  const int K = p.num_vehicles(), n = p.num_tasks();
  if (K == 1) return 0.0;  // the whole problem; the LP bound covers it
  double bound = 0.0;
  for (int k = 0; k < K; ++k) {
    std::vector<int> mine;
    for (int t = 0; t < n; ++t) {
      bool only = p.eligible(k, t);
      for (int j = 0; j < K && only; ++j) only = j == k || !p.eligible(j, t);
      if (only) mine.push_back(t);
    }
    if (mine.empty()) continue;
    const auto closed = closure(p, k, stop);
    if (!closed) break;  // the vehicles done so far still bound the makespan
    const auto& sp = *closed;
    const auto all_nodes = static_cast<std::size_t>(n + 1);
    const std::size_t m = mine.size() + 1;
    VehicleData v;
    v.travel.assign(m, std::vector<double>(m, 0.0));
    std::vector<int> node{0};
    for (int t : mine) node.push_back(t + 1);
    double work = 0.0;
    for (int t : mine) work += p.work(t);
    for (std::size_t a = 0; a < m; ++a)
      for (std::size_t b = 0; b < m; ++b)
        v.travel[a][b] =
            sp[static_cast<std::size_t>(node[a]) * all_nodes + static_cast<std::size_t>(node[b])];
    RoutingProblem single({v}, std::vector<double>(mine.size(), 0.0), false);
    // Any tour of `single` is an upper bound for its z.
    std::vector<int> all(mine.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    const double z_upper = vehicle_time(single, 0, all);
    const LpBoundResult lp = lp_bound(single, z_upper * (1 + 1e-9) + 1e-9, {}, stop);
    bound = std::max(bound, lp.bound + work * (1.0 - 1e-12));
    if (stop.should_stop()) break;
  }
  return bound;
}

LpBoundResult lp_bound(const RoutingProblem& p, double z_upper, const LpBoundOptions& options,
                       const Termination& stop, const std::vector<const CutSeparator*>& extra) {
  LpBoundResult r;
  const RoutingFormulation f(p, z_upper, options.symmetry_breaking, stop);
  OsiClpSolverInterface si;
  quiet(si);
  if (!f.load(si, false, stop)) {
    // Stopped before the LP existed: the trivial bound.
    r.status = stop.status_if_stopped(SolveStatus::TimeLimit);
    return r;
  }
  limit_clp(si, stop);
  si.initialSolve();
  // The bound of the last LP solved to optimality: a resolve cut short by `stop` may end
  // with weaker duals than the round before it.
  double best = 0.0;
  bool solved = false;
  auto take_bound = [&] {
    if (si.isProvenOptimal()) {
      solved = true;
      r.lp_value = si.getObjValue();
      best = std::max(best, safe_dual_bound(si) - f.bound_slack());
    }
  };
  take_bound();
  r.status = SolveStatus::Optimal;
  while (si.isProvenOptimal()) {
    if (!options.separate) break;
    if (r.rounds >= options.max_rounds || stop.should_stop()) {
      r.status = stop.status_if_stopped(SolveStatus::IterationLimit);
      break;
    }
    auto cuts = separate_all(f, si.getColSolution(), options.violation, stop, extra, &r.extra_cuts);
    if (stop.should_stop()) {  // an unfinished round: its cuts are not all there
      r.status = stop.status_if_stopped(SolveStatus::TimeLimit);
      break;
    }
    if (cuts.empty()) break;
    ++r.rounds;
    r.cuts += static_cast<int>(cuts.size());
    std::vector<const OsiRowCut*> ptrs;
    for (const auto& c : cuts) ptrs.push_back(&c);
    si.applyRowCuts(static_cast<int>(ptrs.size()), ptrs.data());
    limit_clp(si, stop);
    si.resolve();
    take_bound();
  }
  if (si.isProvenPrimalInfeasible()) {
    // z <= z_upper cut off every solution: z_upper was below the optimum, a caller error.
    r.status = SolveStatus::Infeasible;
    r.bound = z_upper;
    return r;
  }
  if (!si.isProvenOptimal()) {
    // Stopped inside CLP (or CLP gave up): the dual bound still holds for any multipliers.
    r.status = stop.status_if_stopped(SolveStatus::Feasible);
    if (!solved) r.lp_value = si.getObjValue();
    best = std::max(best, safe_dual_bound(si) - f.bound_slack());
  }
  r.bound = std::max(0.0, best);
  return r;
}

}  // namespace duet
