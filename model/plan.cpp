#include "model/plan.hpp"

#include <cmath>
#include <stdexcept>

namespace duet {

void validate_plan(const Instance& instance, const Plan& plan) {
  if (plan.arms() != instance.num_arms())
    throw PlanError("plan", std::to_string(plan.arms()) + " sequences for a cell of " +
                                std::to_string(instance.num_arms()) + " arms");
  std::vector<int> seen(static_cast<std::size_t>(instance.num_tasks()), 0);
  for (int a = 0; a < plan.arms(); ++a)
    for (const int t : plan.tasks[a]) {
      if (t < 0 || t >= instance.num_tasks()) throw PlanError("plan", "task index out of range");
      if (!instance.serves(a, t))
        throw PlanError("plan", "arm " + instance.arm_name(a) + " cannot serve task id " +
                                    std::to_string(instance.tasks()[t].id));
      ++seen[t];
    }
  for (int t = 0; t < instance.num_tasks(); ++t)
    if (seen[t] != 1)
      throw PlanError("plan", "task id " + std::to_string(instance.tasks()[t].id) +
                                  (seen[t] ? " is done twice" : " is never done"));
}

std::vector<Operation> operation_chain(const Instance& instance, int arm,
                                       const std::vector<int>& tasks) {
  const ArmNodes& nodes = instance.nodes(arm);
  std::vector<Operation> chain;
  int at = 0;
  auto move_to = [&](int node) {
    chain.push_back({OpKind::Move, at, node, 0.0, nodes.travel_time(at, node).value()});
    at = node;
  };
  for (const int t : tasks) {
    move_to(nodes.node_of_task[t]);
    const double work = instance.tasks()[t].work.value();
    if (work > 0.0) chain.push_back({OpKind::Work, at, at, 0.0, work});
  }
  if (instance.return_home() && !tasks.empty()) move_to(0);
  return chain;
}

Schedule schedule_from_starts(const Instance& instance, const Plan& plan,
                              const std::vector<std::vector<double>>& starts) {
  if (starts.size() != plan.tasks.size())
    throw std::logic_error("schedule: wrong number of start-time lists");
  Schedule s(plan.arms());
  for (int a = 0; a < plan.arms(); ++a) {
    s.ops[a] = operation_chain(instance, a, plan.tasks[a]);
    if (starts[a].size() != s.ops[a].size())
      throw std::logic_error("schedule: wrong number of start times");
    for (std::size_t k = 0; k < s.ops[a].size(); ++k) {
      const double d = s.ops[a][k].end - s.ops[a][k].start;
      s.ops[a][k].start = starts[a][k];
      s.ops[a][k].end = starts[a][k] + d;
      s.makespan = std::max(s.makespan, s.ops[a][k].end);
    }
  }
  return s;
}

Schedule schedule_from_starts(const Instance& instance, const Plan& plan,
                              const std::vector<double>& start_a,
                              const std::vector<double>& start_b) {
  return schedule_from_starts(instance, plan, std::vector<std::vector<double>>{start_a, start_b});
}

}  // namespace duet
