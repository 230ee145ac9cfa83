#pragma once
// The route bound of the min-max routing relaxation (papers/bounds.md, "The route bound"):
// for a makespan target T, the covering LP over whole routes of duration <= T,
//   min t  s.t.  sum_{(c, r) covers i} lambda_{c,r} >= 1     every task
//                sum_r lambda_{c,r} <= m_c t                  every vehicle class c (m_c vehicles)
// has t* <= 1 whenever some plan has makespan <= T. For any prizes pi >= 0 per task,
//   t* >= sum_i pi_i / sum_c m_c M_c,   M_c >= the largest prize of a class-c route within T,
// so a ratio above 1 proves that no plan's makespan is <= T. The LP is solved by column
// generation (CLP master, route_pricing.hpp for the columns), and a bisection on T between the
// best known lower bound and the tours' makespan turns the certificates into a lower bound.
// Vehicles with the same matrix and eligibility form one class.
#include <vector>

#include "core/status.hpp"
#include "core/termination.hpp"
#include "model/routing.hpp"
#include "solvers/bounds/route_pricing.hpp"

namespace duet {

struct RouteBoundOptions {
  PricingOptions pricing;
  double precision = 1e-4;   // the bisection stops once (hi - lo) <= precision * hi
  double smoothing = 0.5;    // Wentges' dual smoothing weight of the best certificate's prizes
  long quick_labels = 5000;  // the cheap pricing's label limit (the full one: pricing.max_labels)
};

struct RouteBoundResult {
  double bound = 0.0;  // proven: no plan has a makespan <= bound (the `lower` given, or more)
  // The smallest T whose route LP was found to have a fractional cover with t <= 1: the route
  // bound cannot prove more than T (+infinity if no probe got there).
  double covered_at = 0.0;
  int probes = 0, proofs = 0;  // targets tried, and proven infeasible
  long columns = 0, pricings = 0, labels = 0;
  bool pricing_exact = true;  // every pricing finished its labelling
  // Optimal: the bisection converged with every target decided (proven, or covered), so the
  // bound is the route LP's own limit to the precision.
  SolveStatus status = SolveStatus::Feasible;
};

// lower: a proven lower bound (returned if nothing better is proven); upper: a feasible
// makespan (the bisection's top); seed: a plan whose tours give the first columns (may be empty).
RouteBoundResult route_bound(const RoutingProblem& p, double lower, double upper,
                             const RoutingSolution& seed, const RouteBoundOptions& options = {},
                             const Termination& stop = {});

}  // namespace duet
