#include "solvers/search/plan_timer.hpp"

#include <algorithm>

#include "solvers/search/operators/busy_time.hpp"
#include "solvers/timing/multi_chain.hpp"

namespace duet {

double PlanTimer::busy_time(int arm, const std::vector<int>& tasks) const {
  return arm_busy_time(*instance_, arm, tasks);
}

double PlanTimer::relaxed(const Plan& plan) const {
  double m = 0.0;
  for (int a = 0; a < plan.arms(); ++a)
    m = std::max(m, busy_time(a, plan.tasks[static_cast<std::size_t>(a)]));
  return m;
}

ExactPlanTimer::ExactPlanTimer(const Instance& instance, const ConflictRelation& relation)
    : PlanTimer(instance), relation_(&relation), builder_(instance, relation) {}

double ExactPlanTimer::makespan(const Plan& plan, double cutoff) {
  ++evaluations_;
  return solver_.makespan(builder_.build(plan), cutoff);
}

TimedEventSchedule ExactPlanTimer::schedule(const Plan& plan) {
  ++evaluations_;
  return solver_.solve(builder_.build(plan));
}

MultiChainSchedule ExactPlanTimer::timing(const Plan& plan) {
  const TimedEventSchedule t = schedule(plan);
  MultiChainSchedule out;
  out.status = t.status;
  out.makespan = t.makespan;
  if (t.has_schedule()) out.start = {t.start_a, t.start_b};
  return out;
}

CellPlanTimer::CellPlanTimer(const Instance& instance, const CellConflicts& conflicts)
    : PlanTimer(instance),
      conflicts_(&conflicts),
      node_budget_(Termination::after_iterations(kNodeBudget)) {}

double CellPlanTimer::makespan(const Plan& plan, double cutoff) {
  const MultiChainSchedule s = timing(plan);
  return s.has_schedule() && s.makespan <= cutoff ? s.makespan
                                                  : std::numeric_limits<double>::infinity();
}

MultiChainSchedule CellPlanTimer::timing(const Plan& plan) {
  ++evaluations_;
  MultiChainSchedule s = solver_.solve(problem(plan), node_budget_);
  if (s.status == SolveStatus::IterationLimit) ++unproven_;
  return s;
}

std::unique_ptr<PlanTimer> make_plan_timer(const Instance& instance,
                                           const CellConflicts& conflicts) {
  if (instance.num_arms() == 2)
    return std::make_unique<ExactPlanTimer>(instance, conflicts.two_arm());
  return std::make_unique<CellPlanTimer>(instance, conflicts);
}

}  // namespace duet
