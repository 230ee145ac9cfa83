#pragma once
// Reference solvers of the K-chain timed-event problem (model/multi_chain.hpp) for tiny
// instances, used by the tests only and written apart from the solvers (they share no code with
// solvers/timing/multi_chain*.cpp, nor with the two-chain references). Each conflict is read as
// model.md 4a's interval rule: states X = [p, q] of one chain and Y = [p', q'] of the other
// must satisfy q <= p' or q' <= p. Schedules are earliest starts of a set of difference
// constraints, by Bellman-Ford from scratch (a positive cycle or a moved origin: infeasible).
//  - enumerate_multi_chain: every one of the 2^r choices of one alternative per conflict;
//  - brute_force_multi_chain: depth first, branching on the first conflict the current earliest
//    schedule violates (complete: each child keeps every schedule of one alternative), pruning a
//    node whose earliest schedule is not shorter than the best found.
#include <cstdint>

#include "model/multi_chain.hpp"

namespace duet {

// Optimal or Infeasible; IterationLimit when there are more than `max_conflicts` conflicts.
MultiChainSchedule enumerate_multi_chain(const MultiChainProblem& problem, int max_conflicts = 16);

// Optimal or Infeasible; IterationLimit when the search needs more than `node_limit` nodes.
MultiChainSchedule brute_force_multi_chain(const MultiChainProblem& problem,
                                           std::uint64_t node_limit = 2000000);

}  // namespace duet
