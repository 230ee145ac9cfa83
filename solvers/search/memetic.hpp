#pragma once
// Memetic search on the real objective: the exact asynchronous makespan (model.md 4d).
// A small population of plans (task sequences); children by order crossover of two members or
// by ruin and recreate of one (related removal, busy-time insertion); each child improved by a
// local search whose every accepted move is exactly timed. Moves: relocate,
// swap and reverse within an arm, hand a shared task to the other arm, exchange two shared
// tasks between the arms. A move whose busy-time bound (no waiting) already reaches the
// current makespan is skipped without timing it. Infeasible sequences (a deadlock: no
// collision-free timing) are never accepted. Its own RNG: the same seed and iteration
// limits give the same plan.
#include <cstdint>
#include <iosfwd>
#include <limits>
#include <vector>

#include "model/status.hpp"
#include "solvers/core/termination.hpp"
#include "solvers/search/plan_timer.hpp"

namespace duet {

struct MemeticOptions {
  std::uint64_t seed = 1;
  int population = 12;
  long generations = 100000;     // children; the usual limit is the time
  int local_search_moves = 400;  // tried moves per child (timed or skipped)
  double lower_bound = 0.0;      // a proven bound, for progress and early stop
};

struct MemeticResult {
  SolveStatus status =
      SolveStatus::Feasible;  // Optimal when the bound is met, TimeLimit when stopped
  Plan best;
  double makespan = std::numeric_limits<double>::infinity();
  long generations = 0;
  std::uint64_t evaluations = 0;  // exact timings
  std::uint64_t skipped = 0;      // moves pruned by the busy-time bound
  double seconds = 0.0;
  double seconds_to_best = 0.0;
  // (seconds, makespan) each time the best improved
  std::vector<std::pair<double, double>> history;
};

// `initial`: feasible plans to start from (e.g. the GA's best, exactly timed); at least one.
MemeticResult run_memetic(ExactPlanTimer& timer, const std::vector<Plan>& initial,
                          const MemeticOptions& options, const Termination& stop,
                          std::ostream* progress);

}  // namespace duet
