#pragma once
// Synchronized plans (model.md 4b, the seed's baseline): both arms run M steps together.
// In each step an arm moves to its next node (and works there) or stays idle; the step
// lasts as long as the slower arm, and the two states of a step must not conflict (an
// idle arm is a pose). Makespan = sum of step durations.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/termination.hpp"
#include "model/conflict.hpp"
#include "model/instance.hpp"
#include "model/plan.hpp"

namespace duet {

// The seed paper's methods (synchronized GA, partially asynchronous heuristic) plan two arms.
inline constexpr int kPaperArms = 2;

inline constexpr int kIdle = -1;

// steps[arm][k]: the node the arm moves to in step k, or kIdle. The non-idle entries of an
// arm are its tasks' nodes in order and then, with return_home, node 0.
struct SyncPlan {
  std::array<std::vector<int>, kPaperArms> steps;
  [[nodiscard]] int size() const { return static_cast<int>(steps[0].size()); }
  bool operator==(const SyncPlan&) const = default;
};

struct SyncEvaluation {
  double makespan = 0.0;  // sum of step durations
  int conflicts = 0;      // steps whose two states conflict
  [[nodiscard]] bool feasible() const { return conflicts == 0; }
};

// Per-step view: each arm's state and duration (move + work at its destination; 0 idle).
struct StepTimes {
  std::array<std::vector<ArmState>, kPaperArms> state;
  std::array<std::vector<double>, kPaperArms> duration;
};

// Evaluates sync plans; holds per-node work times so that one evaluation is a single pass.
class SyncEvaluator {
 public:
  SyncEvaluator(const Instance& instance, const ConflictRelation& relation);
  [[nodiscard]] SyncEvaluation evaluate(const SyncPlan& plan) const;
  [[nodiscard]] StepTimes steps(const SyncPlan& plan) const;
  // Duration of arm `a` moving from node u to node v and working at v.
  [[nodiscard]] double step_time(int a, int u, int v) const {
    return instance_->nodes(a).travel_time(u, v).value() + work_[a][static_cast<std::size_t>(v)];
  }
  [[nodiscard]] const Instance& instance() const { return *instance_; }
  [[nodiscard]] const ConflictRelation& relation() const { return *relation_; }

  // The optimal synchronized alignment of fixed sequences: a dynamic program over (i, j),
  // the moves of A and B done, with three steps (both move, only A, only B). Returns the
  // cheapest conflict-free step layout, or, if none exists, the layout with the fewest
  // conflicting steps (then cheapest).
  [[nodiscard]] SyncPlan align(const Plan& plan) const;
  // The same, abandoned (nullopt) when `stop` fires: the table has (p+1)(q+1) cells, three
  // conflict look-ups each, which on a large cell computed on demand takes minutes.
  [[nodiscard]] std::optional<SyncPlan> align(const Plan& plan, const Termination& stop) const;

 private:
  const Instance* instance_;
  const ConflictRelation* relation_;
  std::array<std::vector<double>, kPaperArms> work_;  // per node
};

// The plan (task sequences) of a sync plan.
Plan plan_of(const Instance& instance, const SyncPlan& sync);

// The schedule of a step layout given each arm's start time of every step (idle steps
// give no operation): a move, then work when the destination has a work time.
Schedule step_schedule(const SyncEvaluator& eval, const SyncPlan& sync,
                       const std::array<std::vector<double>, kPaperArms>& start);

// The synchronized schedule: step k starts for both arms when step k-1 ends.
Schedule sync_schedule(const SyncEvaluator& eval, const SyncPlan& sync);

}  // namespace duet
