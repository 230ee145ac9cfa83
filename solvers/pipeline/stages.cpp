#include "solvers/pipeline/stages.hpp"

#include <cmath>

#include <chrono>
#include <limits>
#include <stdexcept>

#include "core/hash.hpp"
#include "solvers/search/plan_timer.hpp"

#include "core/errors.hpp"
#include "model/problem_builder.hpp"
#include "model/relaxation.hpp"
#include "model/verify.hpp"
#include "solvers/timing/coordination.hpp"

namespace duet {

SyncGaResult run_ga_start(const SyncEvaluator& eval, SyncGaOptions options, int keep_best,
                          const Termination& stop, std::ostream* progress,
                          const Termination& first_stop) {
  options.keep_best = keep_best;
  return run_sync_ga(eval, options, stop, progress, first_stop);
}

std::vector<PaperResult> paper_timings(const SyncEvaluator& eval,
                                       const std::vector<SyncPlan>& plans) {
  std::vector<PaperResult> out;
  out.reserve(plans.size());
  for (const SyncPlan& p : plans) out.push_back(paper_heuristic(eval, p));
  return out;
}

std::vector<TimedEventSchedule> exact_timings(const Instance& instance,
                                              const ConflictRelation& relation,
                                              const std::vector<SyncPlan>& plans,
                                              const Termination& stop) {
  CoordinationSolver solver;
  std::vector<TimedEventSchedule> out;
  out.reserve(plans.size());
  for (const SyncPlan& p : plans) {
    if (stop.should_stop()) break;
    out.push_back(solver.solve(timed_event_problem(instance, relation, plan_of(instance, p))));
    // A synchronized plan is itself a collision-free timing of its sequences.
    if (out.back().status != SolveStatus::Optimal)
      throw std::logic_error("a GA plan has no exact timing");
  }
  return out;
}

std::size_t first_best(const std::vector<double>& values) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < values.size(); ++i)
    if (values[i] < values[best]) best = i;
  return best;
}

StartPlans start_plans(const Instance& instance, const std::vector<SyncPlan>& ga_plans,
                       const RelaxationSeedOptions& options, const Termination& stop) {
  StartPlans s;
  s.plans = relaxation_plans(instance, options, stop);
  s.relaxation_count = s.plans.size();
  for (const SyncPlan& sp : ga_plans) s.plans.push_back(plan_of(instance, sp));
  return s;
}

std::optional<BoundReport> relaxation_bound(const Instance& instance, const BoundOptions& options,
                                            const Termination& stop) {
  if (!instance.return_home()) return std::nullopt;
  return compute_bounds(relaxation_of(instance), options, stop);
}

MemeticStage run_memetic_stage(PlanTimer& timer, const std::vector<SyncPlan>& ga_plans,
                               const MemeticStageOptions& options, const Termination& bound_stop,
                               const std::function<Termination()>& start_stop,
                               const std::function<Termination()>& search_stop,
                               std::ostream* progress) {
  using Clock = std::chrono::steady_clock;
  const Instance& instance = timer.instance();
  MemeticStage out;
  auto mark = Clock::now();
  auto phase = [&](const char* name) {
    const auto now = Clock::now();
    out.phases.push_back({name, std::chrono::duration<double>(now - mark).count()});
    mark = now;
  };
  BoundOptions bopt = options.bound;
  bopt.seed = derive_seed(options.seed, kBoundSeed);
  // Not even started once its time is up: its first heuristic run and round-trip pass cannot be
  // cut short, and on a 3 000-task cell they overran a spent limit by 1.6 s.
  if (!bound_stop.should_stop()) out.bound = relaxation_bound(instance, bopt, bound_stop);
  if (out.bound)
    out.lower_bound = out.bound->lower_bound, out.lower_method = out.bound->lower_method;
  if (out.bound && options.conflicts && !bound_stop.should_stop()) {
    // The LP only: it fits the bound phase's seconds (CBC would take what is left of them).
    // Within what the bound phase's own limit leaves (the caller's stop may have none).
    const double spent = std::chrono::duration<double>(Clock::now() - mark).count();
    out.collision = collision_bound(
        instance, *options.conflicts, out.bound->tours, false,
        bound_stop || Termination::after_seconds(std::max(0.0, bopt.time_limit - spent)));
    if (out.collision->bound > out.lower_bound)
      out.lower_bound = out.collision->bound, out.lower_method = out.collision->method;
  }
  const double lb = out.lower_bound;
  phase("bound");
  RelaxationSeedOptions so = options.relaxation;
  so.seed = derive_seed(options.seed, kRelaxationSeed);
  const StartPlans start = start_plans(instance, ga_plans, so, start_stop());
  out.relaxation_plans = start.relaxation_count;
  phase("relaxation_starts");
  // What the relaxation's tours give once collisions count (the search counts its own timings).
  out.relaxation_exact = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; options.time_relaxation_tours && k < start.relaxation_count; ++k)
    out.relaxation_exact = std::min(out.relaxation_exact, timer.makespan(start.plans[k]));
  MemeticOptions mo = options.memetic;
  mo.seed = derive_seed(options.seed, kSearchSeed);
  mo.lower_bound = lb;
  out.search_start = Clock::now();
  out.result = run_memetic(timer, start.plans, mo, search_stop(), progress);
  if (out.result.has_plan()) out.timing = timer.timing(out.result.best);
  phase("search");
  return out;
}

PlanFile verified_plan(const Instance& instance, const CellConflicts& conflicts, const Plan& plan,
                       const Schedule& schedule, const std::string& timing, nlohmann::json meta) {
  const VerifyReport rep = verify_schedule(instance, conflicts, plan, schedule);
  if (!rep.ok())
    throw std::logic_error("a " + timing + " schedule failed verification: " + rep.errors.front());
  return {plan, schedule, timing, std::move(meta)};
}

}  // namespace duet
