#pragma once
// Upper bounds for the routing relaxation: iterated local search. Construction by
// min-max best insertion, local search with 2-opt and or-opt inside a tour and relocate /
// exchange between vehicles, perturbation by ruin-and-recreate (random or related tasks),
// threshold acceptance. Deterministic: the same seed and iteration count give the same
// tours (a Termination that fires early is the only source of non-determinism).
#include <cstdint>

#include "model/routing.hpp"
#include "model/status.hpp"
#include "solvers/core/termination.hpp"

namespace duet {

struct HeuristicOptions {
  std::uint64_t seed = 1;
  long iterations = 4000;  // ruin-and-recreate iterations after the first local optimum
};

struct HeuristicResult {
  RoutingSolution solution;
  RoutingEvaluation evaluation;  // from duet::evaluate on `solution`, not the search's sums
  long iterations = 0;           // iterations actually done
  SolveStatus status = SolveStatus::Feasible;  // TimeLimit if `stop` fired first
};

HeuristicResult solve_heuristic(const RoutingProblem& p, const HeuristicOptions& options = {},
                                const Termination& stop = Termination::never());

}  // namespace duet
