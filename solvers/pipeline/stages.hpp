#pragma once
// The stages that solve() and reproduce() compose, each written once: the GA start, the
// best-of-N timings of the GA's plans, the memetic search's start plans and lower bound,
// and the verified plan file. Each returns its outcome as a value (a status, and a plan or
// none); none throws for a limit or a signal.
#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/cell_conflicts.hpp"
#include "model/conflict.hpp"
#include "model/plan_file.hpp"
#include "model/timed_event.hpp"
#include "solvers/bounds/bounds.hpp"
#include "solvers/bounds/collision_cuts.hpp"
#include "solvers/pipeline/solve.hpp"
#include "solvers/search/memetic.hpp"
#include "solvers/search/plan_timer.hpp"
#include "solvers/search/seeding.hpp"
#include "solvers/seed/paper_heuristic.hpp"
#include "solvers/seed/sync_ga.hpp"

namespace duet {

// The names from which each part of a solve derives its seed (derive_seed in core/hash.hpp).
inline constexpr std::string_view kGaSeed = "ga";
inline constexpr std::string_view kRelaxationSeed = "relaxation";
inline constexpr std::string_view kBoundSeed = "bound";
inline constexpr std::string_view kSearchSeed = "search";

// The synchronized GA keeping its `keep_best` best distinct plans (`best` empty when it found
// none: its status says why). `first_stop` abandons even the first plan (run_sync_ga).
SyncGaResult run_ga_start(const SyncEvaluator& eval, SyncGaOptions options, int keep_best,
                          const Termination& stop, std::ostream* progress,
                          const Termination& first_stop = Termination::never());

// The seed's heuristic on each plan (STEP 5-6), and the exact timing of each plan's sequences.
std::vector<PaperResult> paper_timings(const SyncEvaluator& eval,
                                       const std::vector<SyncPlan>& plans);
// The exact timings, in order, until `stop` fires: a prefix of `plans` (empty if it had fired).
std::vector<TimedEventSchedule> exact_timings(const Instance& instance,
                                              const ConflictRelation& relation,
                                              const std::vector<SyncPlan>& plans,
                                              const Termination& stop = Termination::never());
// Index of the first smallest value (the best-of-N rule: ties go to the better GA rank).
std::size_t first_best(const std::vector<double>& values);

// The memetic search's start: the relaxation's tours (first `relaxation_count` plans), then
// the GA's plans.
struct StartPlans {
  std::vector<Plan> plans;
  std::size_t relaxation_count = 0;
};
StartPlans start_plans(const Instance& instance, const std::vector<SyncPlan>& ga_plans,
                       const RelaxationSeedOptions& options, const Termination& stop);

// A proven lower bound of the collision-free relaxation (papers/model.md 5), or nothing for
// open-path cells, which the relaxation does not model.
std::optional<BoundReport> relaxation_bound(const Instance& instance, const BoundOptions& options,
                                            const Termination& stop);

// The memetic search from the relaxation's tours and the GA's plans (none beyond two arms), on
// the makespan of `timer` (any number of arms, plan_timer.hpp), with the relaxation's proven
// bound for the gap and an early stop: the bound, then the start plans, then the search. Each
// stop condition is made when its phase begins (a budget counts from there).
struct MemeticStageOptions {
  std::uint64_t seed = 1;  // the user's: each part derives its own
  BoundOptions bound;
  RelaxationSeedOptions relaxation;
  MemeticOptions memetic;
  // Also time the relaxation's tours on their own (reproduce's "ideal, exactly timed" row);
  // on large cells that costs as much as the search's own start, so solve does not.
  bool time_relaxation_tours = false;
  // The cell's conflicts: with them (and closed tours) the bound phase also proves the bound that
  // counts collisions (collision_cuts.hpp) in the time the relaxation's bounds leave.
  const CellConflicts* conflicts = nullptr;
};
struct MemeticStage {
  std::optional<BoundReport> bound;               // none for open paths
  std::optional<CollisionBoundResult> collision;  // with MemeticStageOptions::conflicts
  double lower_bound = 0.0;                       // the best of them: on every plan's makespan
  std::string lower_method;                       // the method that proved it
  std::size_t relaxation_plans = 0;               // how many start plans came from the relaxation
  double relaxation_exact = 0.0;  // their best exact makespan (+inf: all deadlock or untimed)
  MemeticResult result;           // without a plan when none was timed (its status says why)
  MultiChainSchedule timing;      // of result.best, by the timer (when result.has_plan())
  std::vector<PhaseTime> phases;
  std::chrono::steady_clock::time_point search_start;  // result.history counts from here
};
MemeticStage run_memetic_stage(PlanTimer& timer, const std::vector<SyncPlan>& ga_plans,
                               const MemeticStageOptions& options, const Termination& bound_stop,
                               const std::function<Termination()>& start_stop,
                               const std::function<Termination()>& search_stop,
                               std::ostream* progress);

// Verifies the schedule against every pair's relation (throws std::logic_error naming the first
// violation: a bug, since every solver's schedule must pass) and returns the plan file.
PlanFile verified_plan(const Instance& instance, const CellConflicts& conflicts, const Plan& plan,
                       const Schedule& schedule, const std::string& timing, nlohmann::json meta);

}  // namespace duet
