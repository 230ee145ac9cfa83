#pragma once
// The exact solver of the whole problem on small cells: which arm does each task, in which order,
// and when, decided together (duet solve --method optimal; papers/bounds.md, "The exact solver of
// small cells"). A depth-first branch and bound over partial plans:
//  - a node gives every arm a prefix of its sequence and says which arms are closed (take no
//    more tasks); it extends the open arm with the least busy prefix (the lowest index on a
//    tie) by each unassigned task that arm serves, or closes it. Every plan is the leaf of
//    exactly one path, so the enumeration is complete and without repeats;
//  - a leaf (every task given) is timed exactly (solvers/timing/multi_chain.hpp, no node budget);
//  - a node is pruned when its lower bound is not below the best plan's makespan. Its bound is
//    the larger of two, both valid for every completion of the node (the argument is in
//    papers/bounds.md): the assignment bound (each arm's prefix, its way home and the cheapest
//    insertion of each unassigned task; the average load of the open arms) and the timing bound
//    (the exact timing of the prefixes with their conflicts, each open arm's remainder a
//    conflict-free tail of proven minimum length).
// Stopped early it returns the best plan and the least bound over the nodes left open.
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "core/status.hpp"
#include "core/termination.hpp"
#include "model/cell_conflicts.hpp"
#include "model/instance.hpp"
#include "model/multi_chain.hpp"
#include "model/plan.hpp"

namespace duet {

struct PlanSearchResult {
  // Optimal (the search ended: `lower` equals `upper` within kPlanSearchTolerance), Infeasible
  // (it ended without a plan: every plan deadlocks), or TimeLimit / Interrupted / IterationLimit
  // (the stop fired; `lower` is the least bound over the open nodes).
  SolveStatus status = SolveStatus::NotFound;
  std::optional<Plan> plan;   // the best plan found (a start plan or a leaf)
  MultiChainSchedule timing;  // its optimal timing (or the best found when stopped in it)
  double upper = std::numeric_limits<double>::infinity();  // its makespan
  double lower = 0.0;        // proven: no plan of the cell has a shorter makespan
  double root_bound = 0.0;   // the bound of the empty plan
  std::uint64_t nodes = 0;   // partial plans bounded
  std::uint64_t leaves = 0;  // complete plans timed
  double seconds = 0.0;
};

// Relative tolerance of the pruning: a node whose bound is within it of the best makespan is
// pruned, so `lower` is reported that much below `upper` when the search ends.
inline constexpr double kPlanSearchTolerance = 1e-9;

// The search from `starts` (plans of the cell, each timed first; may be empty) until it ends or
// `stop` fires (polled every 64 nodes; its iteration limit counts nodes). Never mutates the
// instance.
PlanSearchResult search_plans(const Instance& instance, const CellConflicts& conflicts,
                              const std::vector<Plan>& starts, const Termination& stop);

}  // namespace duet
