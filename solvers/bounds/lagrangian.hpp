#pragma once
// A Held-Karp style Lagrangian lower bound that stays cheap as the cell grows: O(n^2) per
// iteration, no LP.
//
// The vehicles' tours, taken together, are a multigraph in which every task has degree 2
// and the depot degree 2r (r = the vehicles used, 1 <= r <= K); without the depot they are
// r paths, a spanning forest of the tasks with r components. So for any multipliers pi on
// the tasks' degree constraints, with edge costs c(a,b) = the least travel time of a vehicle
// that may serve both ends (depot edges: of a vehicle that may serve the task),
//   sum of travel >= min over r of [ min forest with r components (costs c + pi_a + pi_b)
//                                    + twice the r least depot edges (costs c + pi_b) ]
//                    - 2 sum pi.
// The vehicles' times add the work of every task once, and the makespan is at least their
// mean: makespan >= (that bound + sum of work) / K. Subgradient optimization on pi picks the
// multipliers; every evaluation is a valid bound, the best is kept, less a rounding margin.
#include "core/termination.hpp"
#include "model/routing.hpp"

namespace duet {

struct LagrangianOptions {
  int max_iterations = 3000;
  double initial_step = 2.0;  // Polyak step factor; halved after `patience` iterations
  int patience = 30;          // without improvement
};

struct LagrangianResult {
  double bound = 0.0;      // on the makespan: (sum_bound + work) / K
  double sum_bound = 0.0;  // on the summed travel of all tours (work excluded)
  int iterations = 0;
  bool stopped = false;  // `stop` fired
};

// `sum_upper`: the summed vehicle times of a feasible solution (steers the step size only).
LagrangianResult lagrangian_bound(const RoutingProblem& p, double sum_upper,
                                  const LagrangianOptions& options = {},
                                  const Termination& stop = {});

}  // namespace duet
