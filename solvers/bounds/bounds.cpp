#include "solvers/bounds/bounds.hpp"

#include <algorithm>
#include <chrono>
#include <string>

#include "model/hash.hpp"

#include "solvers/bounds/branch_and_cut.hpp"
#include "solvers/bounds/heuristic.hpp"
#include "solvers/bounds/lower_bounds.hpp"

namespace duet {

BoundReport compute_bounds(const RoutingProblem& p, const BoundOptions& options,
                           const Termination& stop) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  // `stop` may carry a sooner deadline of its own (a command's limit counted from its start).
  const Termination deadline = Termination::after_seconds(options.time_limit) || stop;
  const double budget = std::min(options.time_limit, deadline.remaining_seconds());
  BoundReport rep;

  // Upper bound. The heuristic stops by its iteration count (deterministic); a guard at
  // 40 % of the budget keeps it from eating branch and cut's time.
  const Termination heuristic_stop = Termination::after_seconds(0.4 * budget) || stop;
  bool have = false;
  for (int run = 0; run < std::max(1, options.heuristic_runs); ++run) {
    HeuristicOptions ho;
    ho.seed = derive_seed(options.seed, "run " + std::to_string(run));
    ho.iterations = options.heuristic_iterations;
    const HeuristicResult h = solve_heuristic(p, ho, heuristic_stop);
    if (!have || h.evaluation.makespan < rep.upper_bound) {
      have = true;
      rep.upper_bound = h.evaluation.makespan;
      rep.tours = h.solution;
      rep.evaluation = h.evaluation;
      rep.upper_method = "heuristic";
    }
    if (heuristic_stop.should_stop()) break;
  }

  auto offer = [&](const std::string& method, double value) {
    rep.lower_bounds.push_back({method, value});
    if (rep.lower_method.empty() || value > rep.lower_bound) {
      rep.lower_bound = value;
      rep.lower_method = method;
    }
  };
  const auto round_trip_start = Clock::now();
  offer("round_trip", round_trip_bound(p));
  // One O(K n^2) pass: the LP's formulation makes a few of them, its first allocations not
  // interruptible, so without about five passes' time left it could only overrun the limit.
  const double pass = std::chrono::duration<double>(Clock::now() - round_trip_start).count();
  if (!deadline.should_stop()) offer("dedicated_tasks", dedicated_tasks_bound(p, deadline));
  if (!deadline.should_stop() && deadline.remaining_seconds() >= 5.0 * pass) {
    const LpBoundResult lp = lp_bound(p, rep.upper_bound * (1 + 1e-9) + 1e-9, {}, deadline);
    offer("lp_gsec", lp.bound);
  }

  bool bc_proven = false;
  if (options.branch_and_cut && !deadline.should_stop() &&
      deadline.remaining_seconds() >= 5.0 * pass) {
    BranchCutOptions bo;
    bo.time_limit =
        std::max(0.01, std::min(options.time_limit - elapsed(), deadline.remaining_seconds()));
    const BranchCutResult bc = branch_and_cut(p, rep.tours, bo, deadline);
    offer("branch_and_cut", bc.lower_bound);
    rep.bc_nodes = bc.nodes;
    bc_proven = bc.status == SolveStatus::Optimal;
    if (bc.solution && bc.upper_bound < rep.upper_bound) {
      rep.tours = *bc.solution;
      rep.evaluation = evaluate(p, rep.tours);
      rep.upper_bound = rep.evaluation.makespan;
      rep.upper_method = "branch_and_cut";
    }
  }
  // A lower bound can never usefully exceed a feasible value; clamp rounding residue.
  rep.lower_bound = std::min(rep.lower_bound, rep.upper_bound);
  rep.gap = rep.upper_bound > 0 ? (rep.upper_bound - rep.lower_bound) / rep.upper_bound : 0.0;
  // Not proven: stopped by the deadline or a signal (whichever fired), or, without branch and
  // cut, done.
  if (bc_proven || rep.gap <= 1e-5)
    rep.status = SolveStatus::Optimal;
  else
    rep.status = deadline.status_if_stopped(options.branch_and_cut ? SolveStatus::TimeLimit
                                                                   : SolveStatus::Feasible);
  rep.seconds = elapsed();
  return rep;
}

}  // namespace duet
