#include "solvers/search/plan_timer.hpp"

#include "solvers/search/operators/busy_time.hpp"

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
  return arm_busy_time(*instance_, arm, tasks);
}

}  // namespace duet
