#pragma once
// Timing of K >= 2 chains with pairwise conflicts (model/multi_chain.hpp; model.md 4a read for
// every pair of chains). Two chains are solved exactly in polynomial time (the coordination
// diagram, coordination.hpp); from three chains on the problem is NP-hard, and three methods
// are provided:
//
// Lower bound. Every pair's exact two-chain optimum, and every chain's total duration, is a lower
// bound on the makespan (dropping the other chains only removes constraints).
//
// Priority timing (a heuristic). For an order of the chains, the first is timed alone (earliest
// start) and each next one against the fixed schedules of the earlier ones. Each step is a
// one-dimensional problem solved exactly: the fixed states that conflict with a state of the new
// chain are time intervals, and the clash rule of model.md 4a ([p, q] and [r, w] clash iff
// p < w and r < q) makes
//   - the feasible starts of operation i (duration d): [0, inf) minus the open (r - d, w);
//   - the feasible arrivals at point i: [0, inf) minus the open (r, w); after arriving at e the
//     chain may leave at any time in [e, L(e)], L(e) = the smallest r >= e with w > e;
//   - the arrivals at the last point from which the chain may stay forever: e >= every w,
// each a union of closed intervals. From the arrivals R_i at point i (R_0 = {0}) the departure
// window of an interval [a, b] of R_i is [a, L(b)] (L does not decrease), the starts of op i+1
// are the departure windows met with its feasible starts, and R_{i+1} is those shifted by
// d_{i+1} and met with the point's feasible arrivals. The earliest arrival at the last point
// from which the chain can stay is its end; start times are rebuilt backwards, once with the
// latest arrival at each point and once with the earliest (the chains timed later see different
// fixed schedules). So a step finds a timing whenever one exists for that order and those fixed
// schedules. Several orders are tried (all K! for K <= 4) and the best schedule is returned.
//
// Exact branch and bound over the orientations of the disjunctions (each conflict is an "or" of
// two difference constraints, timed_disjunctions()). A node fixes one alternative of some
// disjunctions; its earliest-start schedule is the longest-path solution of the
// difference-constraint graph of the chain arcs and the chosen alternatives, kept up to date by
// incremental label-correcting propagation (labels are restored from a trail on backtracking).
// When that schedule satisfies every disjunction it is optimal for the node's subtree (every
// schedule of the node is componentwise later, and the makespan does not decrease). Otherwise
// every violated disjunction must still be resolved below the node: an alternative whose shifted
// state cannot end its chain before the incumbent is dropped, which prunes the node when both
// go and adds the other one at once (no branching) when one goes; then the search branches on
// the violated disjunction whose two states overlap earliest, the child with the shorter
// earliest-start makespan first. A node is pruned when max(root lower bound, its earliest-start
// makespan) is not below the incumbent (the priority timing's at first), and the search stops
// when the incumbent meets the root bound. It is complete: every schedule of a node satisfies
// one of the two alternatives of the disjunction branched on, and a disjunction once oriented
// stays satisfied below.
//   Problems whose chains fall into several groups without conflicts between them are solved
// group by group (one chain alone: back to back; two: the coordination diagram).
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "core/termination.hpp"
#include "model/multi_chain.hpp"

namespace duet {

// Max over pairs of the exact two-chain optimum and over chains of their total duration;
// +infinity when some pair is infeasible (then the whole problem is).
double pairwise_lower_bound(const MultiChainProblem& problem);

struct PriorityOptions {
  // How many orders of the chains to try: 0 = the default, every order when K <= 4 (K! <= 24),
  // otherwise a few heuristic ones (identity, reverse, by decreasing and increasing total
  // duration, by decreasing and increasing number of conflicts); n > 0: at most n orders (the
  // heuristic ones first, then further permutations).
  int max_orders = 0;
  // pairwise_lower_bound(problem) when the caller knows it (it decides the status Optimal);
  // NaN: computed here.
  double lower_bound = std::numeric_limits<double>::quiet_NaN();
};

// The best priority timing over the orders tried. Status Optimal when its makespan equals
// pairwise_lower_bound (to 1e-9 relative), otherwise Feasible; Infeasible means only that no
// order tried gave a timing (it is a proof only when the lower bound is infinite): callers fall
// back to the exact method. Every schedule returned passes check_schedule.
MultiChainSchedule solve_multi_chain_priority(const MultiChainProblem& problem,
                                              const PriorityOptions& options = {});

// The priority timing of one order (a permutation of 0..K-1): status Feasible or Infeasible
// (no timing for this order).
MultiChainSchedule solve_multi_chain_order(const MultiChainProblem& problem,
                                           const std::vector<int>& order);

struct MultiChainStats {
  std::uint64_t nodes = 0;   // branch-and-bound nodes evaluated (0 when none was needed)
  double lower_bound = 0.0;  // pairwise_lower_bound
  double first_makespan = std::numeric_limits<double>::infinity();  // the priority timing's
  int groups = 0;  // groups of chains solved separately (no conflicts between groups)
};

// Status Optimal, Infeasible (proven), or TimeLimit / Interrupted (`stop` fired, polled every 64
// nodes) / IterationLimit (more nodes than stop.iteration_limit()), each of the last three with
// the best schedule found if any.
// Reuse one solver for many solves: its buffers are kept.
class MultiChainSolver {
 public:
  MultiChainSolver();
  ~MultiChainSolver();
  MultiChainSolver(MultiChainSolver&&) noexcept;
  MultiChainSolver& operator=(MultiChainSolver&&) noexcept;

  MultiChainSchedule solve(const MultiChainProblem& problem,
                           const Termination& stop = Termination::never());
  // Of the last solve.
  [[nodiscard]] const MultiChainStats& stats() const { return stats_; }

 private:
  struct Search;  // the branch and bound's graph, labels, trail and buffers
  std::unique_ptr<Search> search_;
  MultiChainStats stats_;
};

// One solve with a fresh solver; `stats` (optional) receives the statistics.
MultiChainSchedule solve_multi_chain_exact(const MultiChainProblem& problem,
                                           const Termination& stop = Termination::never(),
                                           MultiChainStats* stats = nullptr);

}  // namespace duet
