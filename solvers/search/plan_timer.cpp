#include "solvers/search/plan_timer.hpp"

namespace duet {

ExactPlanTimer::ExactPlanTimer(const Instance& instance, const ConflictRelation& relation)
    : instance_(&instance), relation_(&relation), builder_(instance, relation) {}

double ExactPlanTimer::makespan(const Plan& plan, double cutoff) {
  ++evaluations_;
  return solver_.makespan(builder_.build(plan), cutoff);
}

TimedEventSchedule ExactPlanTimer::schedule(const Plan& plan) {
  ++evaluations_;
  return solver_.solve(builder_.build(plan));
}

double ExactPlanTimer::busy_time(int arm, const std::vector<int>& tasks) const {
  const ArmNodes& nodes = instance_->nodes(arm);
  double t = 0.0;
  int at = 0;
  for (const int task : tasks) {
    const int v = nodes.node_of_task[task];
    t += nodes.travel_time(at, v).value() + instance_->tasks()[task].work.value();
    at = v;
  }
  if (instance_->return_home() && !tasks.empty()) t += nodes.travel_time(at, 0).value();
  return t;
}

}  // namespace duet
