#pragma once
// The search's evaluation: the exact asynchronous makespan of a plan (model.md 4d), i.e.
// the optimum of its timed-event problem, and a cheap lower bound on it (the longer arm's
// busy time, no waiting), used to skip moves that cannot improve.
#include <cstdint>
#include <limits>

#include "model/plan.hpp"
#include "model/problem_builder.hpp"
#include "solvers/timing/coordination.hpp"

namespace duet {

class ExactPlanTimer {
 public:
  ExactPlanTimer(const Instance& instance, const ConflictRelation& relation);

  // +infinity when the sequences admit no collision-free timing (a deadlock), or when the
  // makespan exceeds `cutoff` (then it is not computed exactly).
  double makespan(const Plan& plan, double cutoff = std::numeric_limits<double>::infinity());
  TimedEventSchedule schedule(const Plan& plan);
  // Plans that differ from the base in one arm are built faster (TimedEventBuilder).
  void set_base(const Plan& plan) { builder_.set_base(plan); }
  // Sum of the arm's move and work times for its sequence.
  [[nodiscard]] double busy_time(int arm, const std::vector<int>& tasks) const;
  [[nodiscard]] double relaxed(const Plan& plan) const {
    return std::max(busy_time(0, plan.tasks[0]), busy_time(1, plan.tasks[1]));
  }
  [[nodiscard]] std::uint64_t evaluations() const { return evaluations_; }
  [[nodiscard]] const Instance& instance() const { return *instance_; }
  [[nodiscard]] const ConflictRelation& relation() const { return *relation_; }

 private:
  const Instance* instance_;
  const ConflictRelation* relation_;
  TimedEventBuilder builder_;
  CoordinationSolver solver_;
  std::uint64_t evaluations_ = 0;
};

}  // namespace duet
