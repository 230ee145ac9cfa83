#pragma once
// Plans and schedules as values (papers/model.md section 4). A plan is each arm's task
// sequence (home first and, with return_home, last; home is not listed). Each arm's timeline
// is a chain of operations: move to task 1, work at task 1 (only when its work time is > 0),
// move to task 2, ..., move home. A schedule gives every operation its start and end.
// Plan files: model/plan_file.hpp; a plan's timed-event problem: model/problem_builder.hpp.
#include <string>
#include <vector>

#include "model/conflict.hpp"  // ArmState
#include "model/instance.hpp"

namespace duet {

struct Plan {
  Plan() = default;
  explicit Plan(int arms) : tasks(static_cast<std::size_t>(arms)) {}
  std::vector<std::vector<int>> tasks;  // per arm: task indices in visiting order
  [[nodiscard]] int arms() const { return static_cast<int>(tasks.size()); }
  bool operator==(const Plan&) const = default;
};

// Throws PlanError unless the plan has one sequence per arm and every task is in exactly one
// sequence, of an arm that may serve it.
void validate_plan(const Instance& instance, const Plan& plan);

enum class OpKind { Move, Work };

struct Operation {
  OpKind kind = OpKind::Move;
  int from = 0;  // node of this arm (a work operation has from == to)
  int to = 0;
  double start = 0.0;
  double end = 0.0;
  [[nodiscard]] ArmState state() const { return {from, to}; }
};

struct Schedule {
  Schedule() = default;
  explicit Schedule(int arms) : ops(static_cast<std::size_t>(arms)) {}
  std::vector<std::vector<Operation>> ops;  // per arm, in chain order
  double makespan = 0.0;
};

// The arm's chain of operations for its task sequence, with durations and no times.
std::vector<Operation> operation_chain(const Instance& instance, int arm,
                                       const std::vector<int>& tasks);

// The schedule of a plan given each operation's start time (per arm, in chain order).
Schedule schedule_from_starts(const Instance& instance, const Plan& plan,
                              const std::vector<std::vector<double>>& starts);
// Two arms: A's starts 1..n and B's 1..m.
Schedule schedule_from_starts(const Instance& instance, const Plan& plan,
                              const std::vector<double>& start_a,
                              const std::vector<double>& start_b);

}  // namespace duet
