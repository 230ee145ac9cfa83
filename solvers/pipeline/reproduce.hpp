#pragma once
// The seed paper's Tables 3 and 4 (GA total, heuristic total, difference) for the GA's N best
// plans, with duet's exact timing of the same plans beside them, the relaxation's heuristic
// "ideal" value and proven lower bound, and the memetic search from the same start.
#include <string>
#include <vector>

#include "model/conflict.hpp"
#include "model/instance.hpp"
#include "model/plan_file.hpp"
#include "solvers/bounds/bounds.hpp"
#include "solvers/bounds/collision_cuts.hpp"
#include "solvers/pipeline/solve.hpp"

namespace duet {

struct ReproduceOptions {
  std::uint64_t seed = 1;
  int plans = 80;
  double bound_time = 30.0;
  double memetic_time = 60.0;
  SyncGaOptions ga;
  RelaxationSeedOptions relaxation;
  MemeticOptions memetic;
  double ga_time_limit = std::numeric_limits<double>::infinity();

  OptionTable table();
  void validate() const;
};

struct ReproduceRow {
  int rank = 0;  // 1-based GA rank
  double sync = 0.0;
  double paper = 0.0;
  double exact = 0.0;
  int desync = 0;
  int steps = 0;
  bool exceptional = false;
};

// The outcome: `complete` when every table and plan below is filled; otherwise `status` says
// why not (the GA found no plan, or a stop came before the search timed one) and `message`
// says it in a line.
struct ReproduceResult {
  bool complete = false;
  SolveStatus status = SolveStatus::Feasible;  // the GA's
  std::string message;
  std::vector<ReproduceRow> rows;  // by GA rank
  std::size_t best_paper = 0, best_exact = 0;
  int exceptional_plans = 0;
  SyncGaResult ga;
  BoundReport bound;                              // the collision-free relaxation's
  std::optional<CollisionBoundResult> collision;  // the bound that counts collisions (its LP)
  double lower_bound = 0.0;                       // the better of the two: on every plan's makespan
  std::string lower_method;
  MemeticResult memetic;
  double tours_exact = 0.0;  // the relaxation's tours, best exact timing (+inf: all deadlock)
  int relaxation_runs = 0;
  // Verified plan files: the best synchronized, heuristic, exact and memetic plans.
  PlanFile best_sync, best_paper_file, best_exact_file, best_memetic;
  TimedEventSchedule memetic_timing;
  double seconds = 0.0;
};

ReproduceResult reproduce(const Instance& instance, const ConflictRelation& relation,
                          const ReproduceOptions& options, const SolveControl& control = {});

// reproduce.md: the summary table and Tables 3 and 4. `command` is the command line shown.
std::string reproduction_markdown(const Instance& instance, const ReproduceResult& r,
                                  const ReproduceOptions& options, const std::string& command);
// reproduce.csv: one line per GA plan.
std::string reproduction_csv(const ReproduceResult& r);

}  // namespace duet
