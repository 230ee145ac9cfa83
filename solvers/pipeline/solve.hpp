#pragma once
// Solving a cell of any number of arms as one library call: `solve(instance, conflicts,
// options, control)` runs one method from start to verified plan and returns the outcome as a
// value: a status and a plan, or a status and why there is none. Everything that composes the
// solvers lives here once: the time budget split, the best-of-N loops of the paper heuristic and
// the exact timing, the memetic search's start plans and its bound (stages.hpp). `duet solve`,
// `duet layout` and sweeps only parse, call and print.
//
// Methods (methods.hpp says which cells each takes; papers/model.md 4b-4d for the timings):
//   sync-ga     the synchronized GA's best plan, timed in synchronized steps (two arms);
//   paper       the GA's N best plans, each through the seed paper's partially asynchronous
//               heuristic; the shortest is kept (two arms);
//   exact       the GA's N best plans' sequences, each timed optimally (exact-async; two arms);
//   relaxation  the collision-free relaxation's tours (routing heuristic), each timed by the
//               cell's plan timer (plan_timer.hpp);
//   memetic     the memetic search on that makespan from the relaxation's tours (and, on two
//               arms, the GA's plans);
//   optimal     small cells: the memetic's plan, then the branch and bound over whole plans
//               (solvers/optimal/plan_search.hpp), which proves the optimum or bounds it.
// One lane for every cell: the plan timer is the coordination diagram on two arms and the
// K-chain branch and bound within a node budget beyond; where it did not prove its timing, the
// chosen plan is re-timed by the branch and bound without the budget, within a reserve of the
// limit (kExactShare of it, at most kExactCap seconds), and its plan file says
// "branch-and-bound" unless that proves the optimum ("exact-async").
#include <chrono>
#include <cstdint>
#include <iosfwd>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/options.hpp"
#include "core/status.hpp"
#include "core/termination.hpp"
#include "model/cell_conflicts.hpp"
#include "model/conflict.hpp"
#include "model/instance.hpp"
#include "model/plan_file.hpp"
#include "solvers/pipeline/methods.hpp"
#include "solvers/search/memetic.hpp"
#include "solvers/search/seeding.hpp"
#include "solvers/seed/sync_ga.hpp"

namespace duet {

struct SolveOptions {
  Method method = Method::Memetic;
  std::uint64_t seed = 1;
  // Seconds for the whole solve (from SolveControl::start). +inf: none; for the memetic
  // search and optimal, none means kDefaultMemeticLimit unless a children limit is set.
  double time_limit = std::numeric_limits<double>::infinity();
  static constexpr double kDefaultMemeticLimit = 60.0;
  long children = 1000000000;  // memetic: limit on children (deterministic with a seed)
  int plans = 80;              // N: GA plans handed to the heuristic, the exact timing, the search
  double bound_time = 10.0;    // memetic: at most this many seconds for the lower bound
  // Memetic budget: shares of the time limit for the GA start, the relaxation's start tours
  // and the lower bound; the search gets what is left.
  double ga_share = 0.1;
  double relaxation_share = 0.5;
  double bound_share = 0.1;
  // optimal: the memetic's share of the limit and its children, for the start plan (a small cell
  // needs a fraction of a second of it; the branch and bound gets the rest).
  double start_share = 0.2;
  long start_children = 20000;
  // optimal: at most this many nodes of the branch and bound; with the start's children limit
  // (and time enough for both) the same result on any machine, where a time limit depends on it.
  long node_limit = 1000000000000000000;
  SyncGaOptions ga;
  RelaxationSeedOptions relaxation;
  MemeticOptions memetic;

  // The solve's own options (the components' tables are ga.table(), ...).
  OptionTable table();
  // The solve's table and every component's, binding this object's fields.
  std::vector<OptionTable> tables();
  // Every table of the solve, validated together; throws UsageError naming the option.
  void validate() const;
  // "--flag value (default d)" for every option that differs from its default.
  [[nodiscard]] std::vector<std::string> non_defaults() const;
  // The settings block of plan files: every option of the tables the method uses.
  [[nodiscard]] nlohmann::json settings() const;
  // The time limit in force: time_limit, or the memetic default.
  [[nodiscard]] double effective_time_limit() const;
  [[nodiscard]] bool children_limited() const { return children < SolveOptions{}.children; }
};

// How a caller controls a running solve: an external stop (SIGINT, a caller's own budget),
// where progress lines go, and when the clock started (a CLI starts it before
// loading the instance, so that --time-limit covers the whole command).
struct SolveControl {
  Termination stop = Termination::interrupted();
  std::ostream* progress = nullptr;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
};

struct PhaseTime {
  std::string phase;  // "ga", "ga_timing", "bound", "relaxation_starts", "timing", "search", ...
  double seconds = 0.0;
};

// The outcome of a solve: always a status; a verified plan whenever one was found. Without one,
// the status says why (TimeLimit or Interrupted: the stop came first; NotFound: the method
// ended without one; Infeasible: none exists) and `message` says it in a line.
struct SolveResult {
  SolveStatus status = SolveStatus::Feasible;
  Method method = Method::Memetic;
  // The plan, its verified schedule, the timing kind and the meta block (written once, from
  // this result, when the plan is).
  std::optional<PlanFile> file;
  std::string message;  // why there is no plan (empty with one)
  [[nodiscard]] bool has_plan() const { return file.has_value(); }
  // +infinity without a plan.
  [[nodiscard]] double makespan() const {
    return file ? file->schedule.makespan : std::numeric_limits<double>::infinity();
  }
  std::optional<double> lower_bound;  // proven, where computed (memetic on closed tours)
  // Which bound it is: the collision-free relaxation's method that proved it ("lp",
  // "lagrangian", "round_trip", ...; bounds.hpp), within the solve's bound budget.
  std::string lower_bound_method;
  [[nodiscard]] std::optional<double> gap() const;
  // (seconds since SolveControl::start, makespan): each verified improvement (memetic: the
  // GA's best plan timed exactly, then the search's).
  std::vector<std::pair<double, double>> history;
  double seconds_to_best = 0.0;
  std::vector<PhaseTime> phases;
  // The GA start (methods that run it).
  std::optional<SyncGaResult> ga;
  // The search (memetic): children, exact timings, pruned moves, operator counts.
  std::optional<MemeticResult> search;
  double seconds = 0.0;
};

// Limits and signals end a solve with its status, never with an exception. Throws UsageError
// for options that do not apply (check_method_applies, methods.hpp: e.g. --method relaxation on
// open paths, sync-ga beyond two arms) or are out of range, std::logic_error for a bug (a
// schedule that fails the verifier).
SolveResult solve(const Instance& instance, const CellConflicts& conflicts,
                  const SolveOptions& options, const SolveControl& control = {});
// A two-arm cell whose relation was built elsewhere (CellConflicts::view).
SolveResult solve(const Instance& instance, const ConflictRelation& relation,
                  const SolveOptions& options, const SolveControl& control = {});

// The machine-readable summary of a solve (`duet solve --json`): method,
// status, makespan, bound and gap, history, phases and counters. Wall-clock facts live here,
// not in the plan file, so plan files stay reproducible.
nlohmann::json summary_json(const SolveResult& result);

}  // namespace duet
