#pragma once
// The independent schedule verifier behind `duet verify`. It shares no timing code with
// the solvers: durations are re-derived from the instance's kinematics, the chains are
// rebuilt from the sequences, and for every pair of arms every pair of time-overlapping states
// (operations and the poses held while waiting, model.md 4a, non-strict) is looked up in
// that pair's conflict relation.
#include <string>
#include <vector>

#include "model/cell_conflicts.hpp"
#include "model/conflict.hpp"
#include "model/plan.hpp"

namespace duet {

struct VerifyReport {
  std::vector<std::string> errors;  // empty: the schedule is valid
  [[nodiscard]] bool ok() const { return errors.empty(); }
};

// `time_tol` (seconds) absorbs floating-point rounding in durations, precedences, overlaps
// and the makespan.
VerifyReport verify_schedule(const Instance& instance, const CellConflicts& conflicts,
                             const Plan& plan, const Schedule& schedule, double time_tol = 1e-9);
// A two-arm cell against the relation of A and B (reports an error for other cells).
VerifyReport verify_schedule(const Instance& instance, const ConflictRelation& relation,
                             const Plan& plan, const Schedule& schedule, double time_tol = 1e-9);

}  // namespace duet
