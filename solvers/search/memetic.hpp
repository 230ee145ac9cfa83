#pragma once
// Memetic search on the real objective: the exact asynchronous makespan (model.md 4d).
// A small population of plans (task sequences); children by order crossover of two members or
// by ruin and recreate of one (related removal, busy-time insertion); each child improved by a
// late-acceptance local search whose every accepted move is exactly timed. The moves
// (operators/, listed in operators/registry.cpp): relocate, swap and reverse within an arm,
// hand a shared task to the other arm, exchange two shared tasks between the arms. A move
// whose busy-time bound (no waiting, updated as a delta) already exceeds the acceptance
// threshold is skipped without timing it. Infeasible sequences (a deadlock: no
// collision-free timing) are never accepted. Its own RNG: the same seed and iteration
// limits give the same plan.
#include <cstdint>
#include <iosfwd>
#include <limits>
#include <vector>

#include "core/options.hpp"
#include "core/status.hpp"
#include "core/termination.hpp"
#include "solvers/search/operators/operator.hpp"
#include "solvers/search/plan_timer.hpp"

namespace duet {

struct MemeticOptions {
  std::uint64_t seed = 1;
  int population = 12;
  int local_search_moves = 400;     // tried moves per child (timed or skipped)
  double lower_bound = 0.0;         // a proven bound, for progress and early stop
  int late_acceptance_length = 40;  // a move may be as bad as the cost this many moves before
  double mutation_rate = 0.5;       // share of children by ruin and recreate (else crossover)
  int ruin_min_tasks = 2;  // ruin removes ruin_min_tasks + uniform [0, max(1, n / ruin_divisor))
  int ruin_divisor = 10;   // (n: the number of tasks)
  double cost_epsilon = 1e-12;      // makespans, busy times and insertion costs this close tie
  double cutoff_slack = 1e-9;       // a candidate is timed with cutoff threshold + this
  double bound_tolerance = 1e-9;    // a makespan this close to lower_bound meets it (stop)
  double delta_margin = 1e-9;       // a delta busy bound this close to the threshold: full pass
  double progress_interval = 2.0;   // seconds between progress lines
  int fill_attempts = 50;           // population fill: at most this many copies per slot
  int fill_perturbation_moves = 5;  // random moves applied to each copy
  int stop_check_interval = 32;     // local-search moves between polls of the stop condition

  // seed and lower_bound are set by the caller (the pipeline); the limit on children is the
  // stop condition's iteration limit (Termination::after_iterations).
  OptionTable table() {
    return OptionTable("memetic")
        .integer("memetic_population", population, "memetic: population size", 1, 100000)
        .integer("memetic_ls_moves", local_search_moves,
                 "memetic: local-search moves tried per child", 0, 1e9)
        .integer("late_acceptance", late_acceptance_length, "memetic: late-acceptance list length",
                 1, 1e6)
        .number("mutation_rate", mutation_rate,
                "memetic: share of children by ruin and recreate (else crossover)", 0.0, 1.0)
        .integer("ruin_min_tasks", ruin_min_tasks, "memetic: fewest tasks a ruin removes", 1, 1e6)
        .integer("ruin_divisor", ruin_divisor,
                 "memetic: a ruin removes up to n / this many more tasks", 1, 1e6)
        .number("cost_epsilon", cost_epsilon, "memetic: costs this close tie", 0.0, 1.0, false,
                false, "s")
        .number("cutoff_slack", cutoff_slack,
                "memetic: candidates are timed up to threshold + this", 0.0, 1.0, false, false, "s")
        .number("bound_tolerance", bound_tolerance,
                "memetic: a makespan this close to the lower bound stops the search", 0.0, 1.0,
                false, false, "s")
        .number("delta_margin", delta_margin,
                "memetic: a delta busy bound this close to the threshold is recomputed in full",
                0.0, 1.0, false, false, "s")
        .number("progress_interval", progress_interval, "memetic: seconds between progress lines",
                0.0, 1e9, false, false, "s")
        .integer("fill_attempts", fill_attempts,
                 "memetic: population fill, perturbed copies tried per slot", 0, 1e6)
        .integer("fill_perturbation_moves", fill_perturbation_moves,
                 "memetic: random moves applied to each fill copy", 0, 1e6)
        .integer("stop_check_interval", stop_check_interval,
                 "memetic: local-search moves between polls of the stop condition", 1, 1e6);
  }
};

struct MemeticResult {
  // Optimal when the bound is met; TimeLimit or Interrupted when stopped; IterationLimit when
  // the stop condition's iteration limit on children ended it. Without a plan (has_plan()
  // false): TimeLimit or Interrupted when the stop came before any start plan was timed,
  // NotFound when every start plan deadlocks (other sequences may not).
  SolveStatus status = SolveStatus::Feasible;
  Plan best;
  double makespan = std::numeric_limits<double>::infinity();
  [[nodiscard]] bool has_plan() const { return makespan < std::numeric_limits<double>::infinity(); }
  long generations = 0;
  std::uint64_t evaluations = 0;  // exact timings
  std::uint64_t skipped = 0;      // moves pruned by the busy-time bound
  double seconds = 0.0;
  double seconds_to_best = 0.0;
  // (seconds, makespan) each time the best improved
  std::vector<std::pair<double, double>> history;
  // Each local-search move in draw order (operators/registry.cpp), then ruin and recreate;
  // operators/operator.hpp defines the counts.
  std::vector<OperatorStats> operators;
};

// `initial`: plans to start from (e.g. the GA's best, exactly timed). Without any that has a
// collision-free timing, or stopped before one was timed, the result has no plan and says why
// (its status). Under a deadline the search ends twice the longest start-plan timing early,
// leaving time for the caller's timing of the best plan.
MemeticResult run_memetic(PlanTimer& timer, const std::vector<Plan>& initial,
                          const MemeticOptions& options, const Termination& stop,
                          std::ostream* progress);

}  // namespace duet
