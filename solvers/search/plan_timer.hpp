#pragma once
// The search's evaluation of a plan: its asynchronous makespan (model.md 4d) and a cheap lower
// bound on it (the busiest arm's busy time, no waiting), used to skip moves that cannot improve.
//  - ExactPlanTimer, two arms: the optimum of the plan's timed-event problem (the coordination
//    diagram, exact and fast);
//  - CellPlanTimer, any number of arms: the branch and bound of the plan's K-chain problem
//    (solvers/timing/multi_chain.hpp) within a node budget, started from the priority timing: the
//    optimum on the search's plans (a fraction of a millisecond on 3 x 50 operations), else the
//    best schedule found; the pipeline re-times the best plan without the budget.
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

class CellPlanTimer final : public PlanTimer {
 public:
  CellPlanTimer(const Instance& instance, const CellConflicts& conflicts);

  // The makespan of schedule() (+infinity when it found none: a deadlock, or none within the
  // node budget).
  double makespan(const Plan& plan,
                  double cutoff = std::numeric_limits<double>::infinity()) override;
  // The branch and bound within the node budget: Optimal, Infeasible, or IterationLimit with
  // the best schedule found (the priority timing's at least, when an order times the plan).
  MultiChainSchedule schedule(const Plan& plan);
  [[nodiscard]] MultiChainProblem problem(const Plan& plan) const {
    return multi_chain_problem(*instance_, *conflicts_, plan);
  }
  [[nodiscard]] const CellConflicts& conflicts() const { return *conflicts_; }
  // Timings the node budget cut short (their makespan is an upper bound only).
  [[nodiscard]] std::uint64_t unproven() const { return unproven_; }

 private:
  const CellConflicts* conflicts_;
  MultiChainSolver solver_;
  std::uint64_t node_budget_ = 20000;
  std::uint64_t unproven_ = 0;
};

}  // namespace duet
