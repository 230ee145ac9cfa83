#pragma once
// Start plans from the collision-free relaxation (model.md 5): the routing heuristic's tours,
// each taken in every combination of directions (four for two arms; see relaxation_plans). They
// ignore collisions, so some of them deadlock or wait a lot, but they carry the balanced split of
// the tasks that the relaxation's bound is made of; on paper102 the best of them is often
// collision-free as it is. Deterministic: fixed seeds and iteration counts, no clock (only `stop`
// can cut it short).
#include <cstdint>
#include <vector>

#include "core/options.hpp"
#include "core/termination.hpp"
#include "model/instance.hpp"
#include "model/plan.hpp"

namespace duet {

struct RelaxationSeedOptions {
  std::uint64_t seed = 1;  // set by the caller (the pipeline derives it)
  int runs = 12;           // heuristic runs, run k seeded by derive_seed(seed, "run k")
  long iterations = 2000;  // ruin-and-recreate iterations per run
  // Distinct near-best tours kept per run (the run's best first). The relaxation's optimum
  // often waits at a collision that a tour a hair longer avoids: on paper102 the optimal tours
  // (18.320 s) time at 18.366 s, while tours found beside them time at 18.326 s.
  int elite = 16;

  OptionTable table() {
    return OptionTable("relaxation")
        .integer("relaxation_runs", runs, "routing-heuristic runs for the relaxation's start tours",
                 0, 1000)
        .integer("relaxation_iterations", iterations,
                 "ruin-and-recreate iterations per relaxation run", 0, 1e12)
        .integer("relaxation_elite", elite,
                 "distinct near-best tours per relaxation run handed to the search", 1, 100000);
  }
};

// Distinct plans, run by run (each run's kept tours best first, each in its directions); empty when
// the relaxation does not apply (return_home false).
std::vector<Plan> relaxation_plans(const Instance& instance, const RelaxationSeedOptions& options,
                                   const Termination& stop);

}  // namespace duet
