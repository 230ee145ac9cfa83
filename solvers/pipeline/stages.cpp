#include "solvers/pipeline/stages.hpp"

#include <stdexcept>

#include "model/errors.hpp"
#include "model/problem_builder.hpp"
#include "model/relaxation.hpp"
#include "model/verify.hpp"
#include "solvers/timing/coordination.hpp"

namespace duet {

SyncGaResult run_ga_start(const SyncEvaluator& eval, SyncGaOptions options, int keep_best,
                          const Termination& stop, std::ostream* progress) {
  options.keep_best = keep_best;
  SyncGaResult ga = run_sync_ga(eval, options, stop, progress);
  if (ga.best.empty())
    throw NoSolution(std::string("no conflict-free synchronized plan found (") +
                     std::string(to_string(ga.status)) + ")");
  return ga;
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
                                              const std::vector<SyncPlan>& plans) {
  CoordinationSolver solver;
  std::vector<TimedEventSchedule> out;
  out.reserve(plans.size());
  for (const SyncPlan& p : plans) {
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

PlanFile verified_plan(const Instance& instance, const ConflictRelation& relation, const Plan& plan,
                       const Schedule& schedule, const std::string& timing, nlohmann::json meta) {
  const VerifyReport rep = verify_schedule(instance, relation, plan, schedule);
  if (!rep.ok())
    throw std::logic_error("a " + timing + " schedule failed verification: " + rep.errors.front());
  return {plan, schedule, timing, std::move(meta)};
}

}  // namespace duet
