#pragma once
// The search's evaluation of a plan: its asynchronous makespan (model.md 4d) and a cheap lower
// bound on it (the busiest arm's busy time, no waiting), used to skip moves that cannot improve.
//  - ExactPlanTimer, two arms: the optimum of the plan's timed-event problem (the coordination
//    diagram, exact and fast);
//  - PriorityPlanTimer, any number of arms: the priority timing of the plan's K-chain problem
//    (solvers/timing/multi_chain.hpp), an upper bound found in microseconds; the pipeline
//    re-times the best plan by the exact branch and bound.
#include <cstdint>
#include <limits>

#include "model/cell_conflicts.hpp"
#include "model/multi_chain.hpp"
#include "model/plan.hpp"
#include "model/problem_builder.hpp"
#include "solvers/timing/coordination.hpp"
#include "solvers/timing/multi_chain.hpp"

namespace duet {

class PlanTimer {
 public:
  explicit PlanTimer(const Instance& instance) : instance_(&instance) {}
  virtual ~PlanTimer() = default;
  PlanTimer(const PlanTimer&) = delete;
  PlanTimer& operator=(const PlanTimer&) = delete;

  // +infinity when the sequences admit no collision-free timing (a deadlock), or when the
  // makespan exceeds `cutoff` (then it need not be computed exactly).
  virtual double makespan(const Plan& plan,
                          double cutoff = std::numeric_limits<double>::infinity()) = 0;
  // Plans that differ from the base in one arm may be built faster.
  virtual void set_base(const Plan& /*plan*/) {}
  // Sum of the arm's move and work times for its sequence.
  [[nodiscard]] double busy_time(int arm, const std::vector<int>& tasks) const;
  [[nodiscard]] double relaxed(const Plan& plan) const;  // the busiest arm's busy time
  [[nodiscard]] std::uint64_t evaluations() const { return evaluations_; }
  [[nodiscard]] const Instance& instance() const { return *instance_; }

 protected:
  const Instance* instance_;
  std::uint64_t evaluations_ = 0;
};

class ExactPlanTimer final : public PlanTimer {
 public:
  ExactPlanTimer(const Instance& instance, const ConflictRelation& relation);

  double makespan(const Plan& plan,
                  double cutoff = std::numeric_limits<double>::infinity()) override;
  TimedEventSchedule schedule(const Plan& plan);
  void set_base(const Plan& plan) override { builder_.set_base(plan); }
  [[nodiscard]] const ConflictRelation& relation() const { return *relation_; }

 private:
  const ConflictRelation* relation_;
  TimedEventBuilder builder_;
  CoordinationSolver solver_;
};

class PriorityPlanTimer final : public PlanTimer {
 public:
  PriorityPlanTimer(const Instance& instance, const CellConflicts& conflicts);

  // The priority timing's makespan (+infinity when no order of the arms times the plan; the
  // plan may still have a timing, which the search then does not see).
  double makespan(const Plan& plan,
                  double cutoff = std::numeric_limits<double>::infinity()) override;
  MultiChainSchedule schedule(const Plan& plan);
  [[nodiscard]] MultiChainProblem problem(const Plan& plan) const {
    return multi_chain_problem(*instance_, *conflicts_, plan);
  }
  [[nodiscard]] const CellConflicts& conflicts() const { return *conflicts_; }
  // Plans no priority order timed, handed to the branch and bound (within its node budget).
  [[nodiscard]] std::uint64_t fallbacks() const { return fallbacks_; }

 private:
  const CellConflicts* conflicts_;
  MultiChainSolver solver_;
  std::uint64_t fallback_nodes_ = 20000;
  std::uint64_t fallbacks_ = 0;
};

}  // namespace duet
