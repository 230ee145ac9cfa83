#pragma once
// Plans and schedules as values (model.md section 4). A plan is each arm's task sequence
// (home first and, with return_home, last; home is not listed). Each arm's timeline is a
// chain of operations: move to task 1, work at task 1 (only when its work time is > 0),
// move to task 2, ..., move home. A schedule gives every operation its start and end.
//
// The plan file (JSON) keeps these keys, which other tools read:
//   "sequences": {"A": [task ids], "B": [task ids]},
//   "schedule": {"A": [{"kind": "move"|"work", "from": node, "to": node, "start": s,
//                       "end": e}, ...], "B": [...]},
//   "makespan": seconds,
// with nodes as task ids or "home", plus "timing" (sync, paper-async, exact-async),
// "instance", "instance_fingerprint", "method", "seed" and "settings".
#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "model/conflict.hpp"
#include "model/instance.hpp"
#include "model/rng.hpp"
#include "model/timed_event.hpp"

namespace duet {

struct Plan {
  std::array<std::vector<int>, kArms> tasks;  // task indices in visiting order
  bool operator==(const Plan&) const = default;
};

// Throws std::invalid_argument unless every task is in exactly one sequence, of an arm
// that may serve it.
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
  std::array<std::vector<Operation>, kArms> ops;
  double makespan = 0.0;
};

// The arm's chain of operations for its task sequence, with durations and no times.
std::vector<Operation> operation_chain(const Instance& instance, int arm,
                                       const std::vector<int>& tasks);

// The timed-event problem (model.md 4a) of a plan: the chains' durations and every
// conflict between their operations and points, looked up in the relation.
TimedEventProblem timed_event_problem(const Instance& instance, const ConflictRelation& relation,
                                      const Plan& plan);

// The schedule of a plan given each operation's start time (1..n, 1..m in chain order).
Schedule schedule_from_starts(const Instance& instance, const Plan& plan,
                              const std::vector<double>& start_a,
                              const std::vector<double>& start_b);

struct PlanFile {
  Plan plan;
  Schedule schedule;
  std::string timing;                              // "sync", "paper-async", "exact-async"
  nlohmann::json meta = nlohmann::json::object();  // method, seed, settings, ...
};

nlohmann::json plan_to_json(const Instance& instance, const PlanFile& file);
// Parses a plan file against the instance: node names must exist and belong to the arm.
// Durations and times are read as written (the verifier checks them).
PlanFile plan_from_json(const Instance& instance, const nlohmann::json& j);

}  // namespace duet
