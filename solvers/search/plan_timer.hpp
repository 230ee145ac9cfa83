#pragma once
// The evaluation of a plan, for every method that times plans (the memetic search, the
// relaxation's tours): its asynchronous makespan (model.md 4d), its timing (one start time per
// operation of each arm: K timelines), and a cheap lower bound on it (the busiest arm's busy
// time, no waiting), used to skip moves that cannot improve. make_plan_timer picks the timer:
//  - ExactPlanTimer, two arms: the optimum of the plan's timed-event problem (the coordination
//    diagram, exact and fast; the same solver the K-chain branch and bound uses for a group of
//    two chains), built incrementally from a base plan;
//  - CellPlanTimer, three or more arms: the branch and bound of the plan's K-chain problem
//    (solvers/timing/multi_chain.hpp) within a node budget, started from the priority timing: the
//    optimum on the search's plans (a fraction of a millisecond on 3 x 50 operations), else the
//    best schedule found; the pipeline re-times the best plan without the budget.
#include <cstdint>
#include <limits>
#include <memory>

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
  // The plan's timing, K timelines: Optimal (the optimal timing of its sequences), Infeasible
  // (they deadlock), or IterationLimit with the best timing found (exact() false only).
  virtual MultiChainSchedule timing(const Plan& plan) = 0;
  // Does timing() always prove the optimal timing (or the deadlock)?
  [[nodiscard]] virtual bool exact() const = 0;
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
  MultiChainSchedule timing(const Plan& plan) override;
  [[nodiscard]] bool exact() const override { return true; }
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
  MultiChainSchedule timing(const Plan& plan) override;
  [[nodiscard]] bool exact() const override { return false; }
  [[nodiscard]] MultiChainProblem problem(const Plan& plan) const {
    return multi_chain_problem(*instance_, *conflicts_, plan);
  }
  [[nodiscard]] const CellConflicts& conflicts() const { return *conflicts_; }
  // Timings the node budget cut short (their makespan is an upper bound only).
  [[nodiscard]] std::uint64_t unproven() const { return unproven_; }

 private:
  const CellConflicts* conflicts_;
  MultiChainSolver solver_;
  static constexpr std::uint64_t kNodeBudget = 20000;  // branch-and-bound nodes per timing
  Termination node_budget_;
  std::uint64_t unproven_ = 0;
};

// The timer of a cell: ExactPlanTimer for two arms (its one relation), CellPlanTimer beyond.
std::unique_ptr<PlanTimer> make_plan_timer(const Instance& instance,
                                           const CellConflicts& conflicts);

}  // namespace duet
