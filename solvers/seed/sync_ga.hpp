#pragma once
// The synchronized genetic algorithm (the seed's baseline, after Yoon et al. 2019), built to
// be strong: a (mu + lambda) population of synchronized plans; order crossover on each arm's
// task sequence (shared tasks follow the parent they come from); the child's idle steps laid
// out optimally by SyncEvaluator::align; then a local search on the step layout (swap,
// relocate, reverse within an arm, hand a shared task to the other arm, move idle steps) with
// one O(M) evaluation per move. Fitness = sum of step durations + a penalty per conflicting
// step. Its own RNG: the same seed and generation limit give the same plans everywhere.
#include <cstdint>
#include <iosfwd>
#include <limits>
#include <vector>

#include "core/options.hpp"
#include "core/status.hpp"
#include "core/termination.hpp"
#include "solvers/seed/sync_plan.hpp"

namespace duet {

struct SyncGaOptions {
  std::uint64_t seed = 1;          // set by the caller (the pipeline derives it)
  int keep_best = 80;              // distinct feasible plans returned; set by the caller
  int population = 30;             // mu
  int offspring = 30;              // lambda, per generation
  long generations = 200;          // limit (deterministic)
  int local_search_moves = 3000;   // evaluations per child
  double conflict_penalty = 10.0;  // seconds per conflicting step
  double immigrant_share = 0.1;    // children built from scratch

  OptionTable table() {
    return OptionTable("ga")
        .integer("generations", generations, "GA generation limit (deterministic)", 0, 1e12)
        .integer("population", population, "GA population size", 2, 100000)
        .integer("offspring", offspring, "GA children per generation", 1, 100000)
        .integer("ls_moves", local_search_moves, "GA local-search evaluations per child", 0, 1e9)
        .number("conflict_penalty", conflict_penalty, "GA fitness penalty per conflicting step",
                0.0, 1e9, false, false, "s")
        .number("immigrant_share", immigrant_share, "GA share of children built from scratch", 0.0,
                1.0);
  }
};

struct SyncGaResult {
  // Feasible (its generations done), TimeLimit or Interrupted (stopped early), NotFound (its
  // generations done without a conflict-free plan: no proof that none exists)
  SolveStatus status = SolveStatus::NotFound;
  std::vector<SyncPlan> best;     // distinct, feasible, best first
  std::vector<double> makespans;  // of `best`
  long generations = 0;
  std::uint64_t evaluations = 0;  // O(M) fitness evaluations
  double seconds = 0.0;
  // The longest complete alignment, in seconds: it looks up about the conflicts that one
  // exact timing of a plan does, so callers budget timings by it.
  double longest_alignment = 0.0;
};

// `progress` (may be null) receives a line every few generations. `stop` ends the run (every
// construction under way included) once the first individual exists; `first_stop` abandons
// even that one (a caller's hard limit or a signal; on a large cell one alignment takes
// minutes). A run that found no feasible plan returns `best` empty: status NotFound, or
// first_stop's reason when it fired first.
SyncGaResult run_sync_ga(const SyncEvaluator& eval, const SyncGaOptions& options,
                         const Termination& stop, std::ostream* progress,
                         const Termination& first_stop = Termination::never());

}  // namespace duet
