#pragma once
// duet bench-timing (bench/timing_bench.cpp has the tables): the exact coordination-diagram
// algorithm on random cell-like problems against the CBC MILP, on a cell's plans, and the
// K-chain branch and bound.
#include <cstdint>
#include <limits>
#include <string>

#include "model/conflict_cache.hpp"
#include "solvers/seed/sync_ga.hpp"

namespace duet::bench {

struct TimingBenchOptions {
  int problems = 200;
  int milp_problems = 10;
  double milp_time_limit = 30.0;
  double threshold = 1.5;
  std::string instance;  // optional: also time the plans of this cell
  bool cell_only = false;
  bool multi_chain = false;  // only the K-chain table (random cell-like problems of 3-4 chains)
  // Only the local-search table: --problems moves drawn from this plan file's plan (of
  // `instance`) as the memetic search draws them, timed as it times them.
  std::string search_plan;
  double search_cutoff = 0.01;  // the cutoff: this share above the plan's makespan
  RelationOptions relation;
  SyncGaOptions ga;
  std::uint64_t seed = 1;
  double time_limit = std::numeric_limits<double>::infinity();  // for the GA
  bool quiet = false;
};

// The tables of `duet bench-timing` on stdout (Markdown), progress on stderr unless quiet.
void run_timing_bench(const TimingBenchOptions& options);

}  // namespace duet::bench
