#pragma once
// Reference solvers of the timed-event problem for tiny instances, used by the tests only.
// Both work directly on the disjunctions of model.md 4a (no geometry):
//  - enumerate_orientations: every one of the 2^r choices of one alternative per conflict,
//    the earliest schedule of each by a longest path (Bellman-Ford with cycle detection);
//  - brute_force: the same search, branching only on a disjunction the current earliest
//    schedule violates (complete: each child keeps every schedule of one alternative).
#include <cstdint>

#include "model/timed_event.hpp"

namespace duet {

// Optimal (status Optimal) or Infeasible; status IterationLimit when more than `max_conflicts`
// disjunctions (2^r orientations would be too many).
TimedEventSchedule enumerate_orientations(const TimedEventProblem& problem, int max_conflicts = 16);

// Optimal or Infeasible; status IterationLimit when the search needs more than `node_limit` nodes.
TimedEventSchedule brute_force(const TimedEventProblem& problem,
                               std::uint64_t node_limit = 2000000);

}  // namespace duet
