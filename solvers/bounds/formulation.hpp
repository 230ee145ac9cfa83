#pragma once
// The vehicle-indexed (three-index) integer formulation of the routing relaxation, shared
// by the LP bound and branch and cut. Per vehicle k, over its depot and eligible tasks:
//   x[k][a][b]  edge a-b used (binary; a depot edge may be 2: a tour with one task),
//   y[k][i]     task i served by k (binary),  u[k]  vehicle k leaves its depot (binary),
//   z           the makespan (continuous, 0 <= z <= z_upper).
//   min z  s.t.  sum_k y[k][i] = 1                        every task served once
//                x[k](delta(i)) = 2 y[k][i],  x[k](delta(0)) = 2 u[k],  y[k][i] <= u[k]
//                c_k x[k] + sum_i w_i y[k][i] <= z        makespan
//                x[k](delta(S)) >= 2 y[k][i]  for S a set of tasks, i in S   (GSEC, separated)
// plus, for identical vehicles, symmetry breaking (vehicle k's smallest task exceeds
// vehicle k-1's: y[k][i] <= sum_{j<i} y[k-1][j]) and, where it is proven harmless (see
// forces_all_vehicles), u[k] = 1. The edge cost c_k(a,b) = min(travel(a,b), travel(b,a)),
// so the model never overestimates a tour.
#include <optional>
#include <vector>

#include "core/termination.hpp"
#include "model/routing.hpp"

class OsiSolverInterface;
class OsiRowCut;

namespace duet {

class RoutingFormulation {
 public:
  // z_upper must be >= the optimum (e.g. a heuristic makespan): then bounding z keeps the
  // optimum feasible and makes every column bounded, which the safe dual bound needs.
  // Building takes O(K n^2), plus O(n^3) for the triangle check of forces_all_vehicles, which
  // gets at most a fifth of the time `stop` leaves (unfinished: the vehicles are not forced).
  // When `stop` fires first the formulation is left incomplete() and cannot be loaded.
  RoutingFormulation(const RoutingProblem& p, double z_upper, bool symmetry_breaking = true,
                     const Termination& stop = {});
  [[nodiscard]] bool complete() const { return complete_; }

  // Loads the columns and base rows; `integer` marks x, y, u as integer. Returns false (and
  // loads nothing) when the formulation is incomplete, `stop` fires while the rows are made,
  // or `stop` leaves too little time for CLP's own (uninterruptible) copy of a large model.
  bool load(OsiSolverInterface& si, bool integer, const Termination& stop = {}) const;
  [[nodiscard]] int num_cols() const { return num_cols_; }
  [[nodiscard]] int z_col() const { return 0; }
  // y or u: who serves what (branched on first).
  [[nodiscard]] bool is_assignment_column(int c) const {
    return assignment_col_[static_cast<std::size_t>(c)] != 0;
  }

  // Exact GSEC separation: for every vehicle and task i with y > eps, a max-flow / min-cut
  // between i and the depot in the support graph; a cut below 2 y_m - eps (m the task of
  // largest y on i's side) gives a violated GSEC. Distinct sets only. When `stop` fires the
  // cuts found so far are returned (each one valid).
  [[nodiscard]] std::vector<OsiRowCut> separate(const double* sol, double eps,
                                                const Termination& stop = {}) const;

  // The same plan in the model's conventions: every vehicle used if forced (tasks moved
  // from tours with >= 2 tasks), identical vehicles ordered by their smallest task.
  [[nodiscard]] RoutingSolution canonical(const RoutingSolution& s) const;
  // Column vector of canonical(s) (z = the model's makespan of it).
  [[nodiscard]] std::vector<double> encode(const RoutingSolution& s) const;
  // Tours from an integral column vector, or nullopt if it is not one tour per used vehicle.
  [[nodiscard]] std::optional<RoutingSolution> decode(const double* sol) const;

  // True when u[k] = 1 was imposed: identical vehicles, every task eligible, n >= K and
  // the triangle inequality holds up to a measured violation v. Then some optimal solution
  // uses every vehicle (a task moved from a tour with >= 2 tasks to an empty vehicle does
  // not raise the makespan), up to an error bound_slack() = 2 K (n + 1) v that every bound
  // from this formulation subtracts.
  [[nodiscard]] bool forces_all_vehicles() const { return force_all_; }
  [[nodiscard]] bool breaks_symmetry() const { return symmetry_; }
  [[nodiscard]] double bound_slack() const { return slack_; }

  // The columns, for separators of other cut families (collision_cuts.hpp). Vehicle k's local
  // nodes are 0 (its depot) and its eligible tasks; vehicle_nodes(k)[la] is the problem node.
  [[nodiscard]] const std::vector<int>& vehicle_nodes(int k) const {
    return nodes_[static_cast<std::size_t>(k)];
  }
  [[nodiscard]] int x_index(int k, int la, int lb) const;  // la != lb
  [[nodiscard]] int y_index(int k, int la) const {         // la >= 1
    return y_col_[static_cast<std::size_t>(k)][static_cast<std::size_t>(la)];
  }
  [[nodiscard]] double edge_cost(int k, int la, int lb) const {
    const auto m = nodes_[static_cast<std::size_t>(k)].size();
    return cost_[static_cast<std::size_t>(k)]
                [static_cast<std::size_t>(la) * m + static_cast<std::size_t>(lb)];
  }

 private:
  const RoutingProblem* p_;
  double z_upper_;
  bool symmetry_;
  bool complete_ = false;
  double build_seconds_ = 0.0;  // the constructor's, to judge the time load() needs
  bool force_all_ = false;
  double slack_ = 0.0;
  int num_cols_ = 0;
  std::vector<std::vector<int>> nodes_;    // per vehicle: local index -> problem node
  std::vector<std::vector<int>> local_;    // per vehicle: problem node -> local or -1
  std::vector<std::vector<int>> x_col_;    // per vehicle: la*m+lb -> column or -1
  std::vector<std::vector<double>> cost_;  // per vehicle: la*m+lb -> edge cost
  std::vector<std::vector<int>> y_col_;    // per vehicle: local task index -> column
  std::vector<int> u_col_;
  std::vector<char> assignment_col_;
};

// A lower bound on min c^T x over {row bounds, column bounds} that holds for ANY row
// multipliers (here: the solver's duals, whatever their accuracy): each multiplier is
// paired with the row bound its sign calls for (set to 0 if that bound is infinite),
// reduced costs are recomputed from the matrix, each column takes the worse end of its
// (finite) bounds, and 1e-9 of the summed magnitudes is subtracted for rounding. Returns
// -infinity if some column with a negative (positive) reduced cost has no finite upper
// (lower) bound.
double safe_dual_bound(const OsiSolverInterface& si);

}  // namespace duet
