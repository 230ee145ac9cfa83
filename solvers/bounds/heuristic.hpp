#pragma once
// Upper bounds for the routing relaxation: ruin and recreate under simulated annealing on
// the makespan. Construction by min-max best insertion; each iteration removes strings of
// consecutive tasks near a random task (half the time one of the longest tour's; SISR,
// Christiaens and Vanden Berghe 2020), reinserts them by least makespan increase, then
// improves the changed tours (2-opt, or-opt) and all tours together (relocate, exchange,
// 2-opt* by the leximax of the vehicle times), all on nearest-neighbour candidate lists
// (tour_moves.hpp). Deterministic: the same seed and iteration count give the same tours (a
// Termination that fires early is the only source of non-determinism).
#include <cstdint>
#include <vector>

#include "core/status.hpp"
#include "core/termination.hpp"
#include "model/routing.hpp"

namespace duet {

struct HeuristicOptions {
  std::uint64_t seed = 1;
  long iterations = 4000;  // ruin-and-recreate iterations after the first local optimum
                           // (the annealing schedule spans them)
  double target = 0.0;     // stop once the makespan is at most this (a proven lower bound)
  // Keep the `elite` best distinct solutions the search accepted (by makespan, then summed
  // time), for callers that judge tours by more than the relaxation's makespan: the memetic
  // search times them with collisions. 0: none kept (the bound's runs); the tours returned do
  // not depend on it.
  int elite = 0;
};

struct HeuristicResult {
  RoutingSolution solution;
  RoutingEvaluation evaluation;  // from duet::evaluate on `solution`, not the search's sums
  long iterations = 0;           // iterations actually done
  double seconds_to_best = 0.0;  // when the returned tours were found, from the call's start
  SolveStatus status = SolveStatus::Feasible;  // TimeLimit if `stop` fired first
  // At most options.elite distinct solutions, best first (the returned tours among them).
  std::vector<RoutingSolution> elite;
};

HeuristicResult solve_heuristic(const RoutingProblem& p, const HeuristicOptions& options = {},
                                const Termination& stop = Termination::never());

}  // namespace duet
