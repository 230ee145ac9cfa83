#pragma once
// The independent schedule verifier behind `duet verify`. It shares no timing code with
// the solvers: durations are re-derived from the instance's kinematics, the chains are
// rebuilt from the sequences, and every pair of time-overlapping states of the two arms
// (operations and the poses held while waiting, model.md 4a, non-strict) is looked up in
// the conflict relation.
#include <string>
#include <vector>

#include "model/conflict.hpp"
#include "model/plan.hpp"

namespace duet {

struct VerifyReport {
  std::vector<std::string> errors;  // empty: the schedule is valid
  [[nodiscard]] bool ok() const { return errors.empty(); }
};

// `time_tol` (seconds) absorbs floating-point rounding in durations, precedences, overlaps
// and the makespan.
VerifyReport verify_schedule(const Instance& instance, const ConflictRelation& relation,
                             const Plan& plan, const Schedule& schedule, double time_tol = 1e-9);

}  // namespace duet
