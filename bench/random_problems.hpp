#pragma once
// Random problems and plans for the benchmarks (duet bench-*) and the tests, deterministic given
// the Rng. No production code uses them.
#include "core/rng.hpp"
#include "model/instance.hpp"
#include "model/multi_chain.hpp"
#include "model/plan.hpp"
#include "model/timed_event.hpp"

namespace duet::bench {

// Random timed-event problems.
struct RandomTimingSpec {
  int n = 5, m = 5;
  double density = 0.2;       // probability that a given (i, j) pair of a kind conflicts
  double zero_share = 0.2;    // probability that a duration is exactly 0
  bool dyadic = false;        // durations in {0.25, 0.5, ..., 3}: exact sums, many exact ties
  bool end_conflicts = true;  // allow point-point conflicts at (0, 0) and (n, m)
};

TimedEventProblem random_timing_problem(Rng& rng, const RandomTimingSpec& spec);

// A cell-like problem: moves alternate with zero-duration work ops; every state of each arm has a
// depth into the shared middle of the cell (a random walk in [0, 1]) and two states conflict when
// both are deep enough. Points take the depth of the pose they stand at (the end of the move
// into them), so conflicts come in the clustered blocks a real cell shows.
TimedEventProblem random_cell_like_problem(Rng& rng, int ops_per_arm, double threshold = 1.5);

// Random K-chain problems: each chain gets a length in [min_ops, max_ops]; each pair of chains
// has conflicts with probability pair_share, then each (i, j) pair of a kind with probability
// `density` (durations and end conflicts as in RandomTimingSpec).
struct RandomMultiChainSpec {
  int chains = 3;
  int min_ops = 1, max_ops = 6;
  double density = 0.2;
  double pair_share = 1.0;
  double zero_share = 0.2;
  bool dyadic = false;
  bool end_conflicts = true;
};

MultiChainProblem random_multi_chain_problem(Rng& rng, const RandomMultiChainSpec& spec);

// K arms of a cell in a row, like random_cell_like_problem: moves alternate with zero-duration
// work ops, every state has a depth into the shared middle (a random walk in [0, 1] that drifts
// back out, so that excursions are shorter than random_cell_like_problem's; home and the last
// point shallow), and two states of neighbouring arms conflict when their depths add
// up to more than `threshold` (arms two or more apart: more than threshold + 0.3), so conflicts
// cluster in the stretches where the arms reach into the middle.
MultiChainProblem random_cell_like_multi_chain(Rng& rng, int chains, int ops_per_chain,
                                               double threshold = 1.5);

// A uniformly random valid plan: each shared task to a random arm, each sequence shuffled
// (such plans have dense conflicts).
Plan random_plan(const Instance& instance, Rng& rng);

}  // namespace duet::bench
