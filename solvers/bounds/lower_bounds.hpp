#pragma once
// Proven lower bounds on the optimal makespan of the routing relaxation.
#include <string>

#include "core/status.hpp"
#include "core/termination.hpp"
#include "model/routing.hpp"
#include "solvers/bounds/cut_separator.hpp"

namespace duet {

// max over tasks of min over eligible vehicles of (shortest-path round trip from the
// vehicle's depot + work): the vehicle serving a task drives a closed walk through it.
double round_trip_bound(const RoutingProblem& p);

// max over vehicles k of the LP bound of the tour through k's dedicated tasks (those only
// k may serve), on the shortest-path closure of k's matrix, + their work: k's tour visits
// them all, and shortcutting it in the (metric) closure gives a tour of just them.
// 0 if no task is dedicated.
double dedicated_tasks_bound(const RoutingProblem& p, const Termination& stop = {});

struct LpBoundOptions {
  bool separate = true;     // false: degree constraints only (to show what the cuts add)
  int max_rounds = 1000;    // separation rounds
  double violation = 1e-6;  // minimum violation of a separated cut
  bool symmetry_breaking = true;
};

struct LpBoundResult {
  double bound = 0.0;     // proven: safe dual bound - formulation slack
  double lp_value = 0.0;  // CLP's objective (not itself a proof)
  int rounds = 0, cuts = 0;
  int extra_cuts = 0;                          // of `cuts`, from the extra separators
  SolveStatus status = SolveStatus::Feasible;  // Optimal: separation converged
};

// LP relaxation of the three-index formulation (see formulation.hpp), GSECs separated
// exactly by min cut, and the cuts of each `extra` separator, until none is violated by more
// than `violation`. `z_upper` must be at least the optimum (a heuristic makespan); with extra
// separators, any finite value (the LP's value never exceeds it, so it bounds what lies above).
LpBoundResult lp_bound(const RoutingProblem& p, double z_upper, const LpBoundOptions& options = {},
                       const Termination& stop = {},
                       const std::vector<const CutSeparator*>& extra = {});

}  // namespace duet
