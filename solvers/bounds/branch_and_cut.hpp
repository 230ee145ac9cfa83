#pragma once
// Branch and cut with CBC on the three-index formulation (formulation.hpp): GSECs separated
// exactly by min cut in a CglCutGenerator, called at every node and on every integer
// solution (so a solution with a subtour is cut off, never accepted), symmetry broken for
// identical vehicles, branching on assignments (y, u) before edges.
#include <optional>
#include <vector>

#include "core/status.hpp"
#include "core/termination.hpp"
#include "model/routing.hpp"
#include "solvers/bounds/cut_separator.hpp"

namespace duet {

struct BranchCutOptions {
  double time_limit = 60.0;  // seconds (CBC's own clock, plus `stop`)
  bool symmetry_breaking = true;
  bool cbc_cuts = true;  // also CBC's Gomory / MIR / knapsack cuts
  int log_level = 0;
  int number_strong = -1;  // CBC's strong-branching candidates; -1: CBC's default
};

struct BranchCutResult {
  // Proven: min(CBC's best possible, CBC's incumbent) - cutoff increment - 1e-6 relative
  // - formulation slack (see branch_and_cut.cpp).
  double lower_bound = 0.0;
  std::optional<RoutingSolution> solution;     // best tours, re-evaluated; at least `initial`
  double upper_bound = 0.0;                    // makespan of `solution` (infinity if none)
  SolveStatus status = SolveStatus::Feasible;  // Optimal, TimeLimit, Infeasible
  long nodes = 0;
  double seconds = 0.0;
  double solution_seconds = -1.0;  // when CBC found its last incumbent (-1: none found)
};

// `initial` (e.g. the heuristic's tours) is passed to CBC as its first incumbent. With `extra`
// separators (e.g. conflict-clique cuts) their cuts are separated alike; the objective then is
// the makespan under those cuts, `cap` (finite, at least `initial`'s makespan and above every
// extra cut at `initial`: e.g. the tours' summed times) is the start incumbent's value and the
// upper bound, and no tours are returned beyond `initial`. Symmetry breaking must be off then.
BranchCutResult branch_and_cut(const RoutingProblem& p,
                               const std::optional<RoutingSolution>& initial,
                               const BranchCutOptions& options = {}, const Termination& stop = {},
                               const std::vector<const CutSeparator*>& extra = {},
                               double cap = 0.0);

}  // namespace duet
