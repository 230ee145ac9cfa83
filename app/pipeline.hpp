#pragma once
// What `solve` and `reproduce` share: GA flags, and writing plan files that have passed the
// independent verifier (every plan duet writes does).
#include <CLI/CLI.hpp>
#include <limits>
#include <string>

#include "app/common.hpp"
#include "model/plan.hpp"
#include "solvers/core/termination.hpp"
#include "solvers/paper/sync_ga.hpp"

namespace duet::app {

struct GaFlags {
  std::uint64_t seed = 1;
  long generations = SyncGaOptions{}.generations;
  double time_limit = std::numeric_limits<double>::infinity();
  int population = SyncGaOptions{}.population;
  int offspring = SyncGaOptions{}.offspring;
  int local_search_moves = SyncGaOptions{}.local_search_moves;
  bool quiet = false;
};
void add_ga_flags(CLI::App* sub, GaFlags& flags);
SyncGaOptions ga_options(const GaFlags& flags, int keep_best);
// The time limit (if any) or SIGINT, whichever comes first.
Termination termination(double time_limit);
nlohmann::json ga_settings(const GaFlags& flags);

// Verifies the schedule (throws std::logic_error naming the first violation: a bug, since
// every solver's schedule must pass) and returns the plan file.
PlanFile verified_plan(const Instance& instance, const ConflictRelation& relation, const Plan& plan,
                       const Schedule& schedule, const std::string& timing, nlohmann::json meta);
void write_plan(const Instance& instance, const PlanFile& file, const std::string& path);

}  // namespace duet::app
