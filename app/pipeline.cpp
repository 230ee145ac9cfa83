#include "app/pipeline.hpp"

#include <stdexcept>

#include "model/verify.hpp"

namespace duet::app {

void add_ga_flags(CLI::App* sub, GaFlags& f) {
  sub->add_option("--seed", f.seed, "random seed")->capture_default_str();
  sub->add_option("--generations", f.generations, "GA generation limit (deterministic)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_option("--time-limit", f.time_limit,
                  "wall-clock limit in seconds for the whole solve (the best plan so far is kept)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--population", f.population, "GA population size")
      ->check(CLI::Range(2, 100000))
      ->capture_default_str();
  sub->add_option("--offspring", f.offspring, "GA children per generation")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  sub->add_option("--ls-moves", f.local_search_moves, "local-search evaluations per child")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_flag("--quiet", f.quiet, "no progress on stderr");
}

SyncGaOptions ga_options(const GaFlags& f, int keep_best) {
  SyncGaOptions o;
  o.seed = f.seed;
  o.generations = f.generations;
  o.population = f.population;
  o.offspring = f.offspring;
  o.local_search_moves = f.local_search_moves;
  o.keep_best = keep_best;
  return o;
}

Termination termination(double time_limit) {
  return Termination::after_seconds(time_limit) || Termination::interrupted();
}

nlohmann::json ga_settings(const GaFlags& f) {
  nlohmann::json j = {{"generations", f.generations},
                      {"population", f.population},
                      {"offspring", f.offspring},
                      {"ls_moves", f.local_search_moves}};
  if (f.time_limit < std::numeric_limits<double>::infinity()) j["time_limit"] = f.time_limit;
  return j;
}

PlanFile verified_plan(const Instance& instance, const ConflictRelation& relation, const Plan& plan,
                       const Schedule& schedule, const std::string& timing, nlohmann::json meta) {
  const VerifyReport rep = verify_schedule(instance, relation, plan, schedule);
  if (!rep.ok())
    throw std::logic_error("internal error: a " + timing +
                           " schedule failed verification: " + rep.errors.front());
  return {plan, schedule, timing, std::move(meta)};
}

void write_plan(const Instance& instance, const PlanFile& file, const std::string& path) {
  write_file_atomic(path, plan_to_json(instance, file).dump(2) + "\n");
}

}  // namespace duet::app
