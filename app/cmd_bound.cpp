// duet bound: proven lower and heuristic upper bounds for the collision-free relaxation
// (min-max multi-vehicle routing), of a cell INSTANCE (each arm a vehicle with its own
// travel times) or of a TSPLIB file (--tsplib, node 1 the shared depot, mTSPLib reading).
// With --collisions, a cell also gets the bound that counts collisions (the relaxation's LP with
// conflict-clique cuts, solvers/bounds/collision_cuts.hpp), a bound on every plan's makespan.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "app/command.hpp"
#include "app/common.hpp"

#include "model/conflict_cache.hpp"
#include "model/relaxation.hpp"
#include "model/tsplib.hpp"
#include "solvers/bounds/bounds.hpp"
#include "solvers/bounds/collision_cuts.hpp"

namespace duet::app {
namespace {

struct BoundFlags {
  std::string instance;
  std::string tsplib;
  int vehicles = 2;
  bool json = false;
  std::string out;
  BoundOptions options;
  bool collisions = false;
  double collision_share = 0.5;
};

nlohmann::json report_json(const BoundReport& r) {
  nlohmann::json lbs = nlohmann::json::object();
  nlohmann::json when = nlohmann::json::object();
  for (const auto& b : r.lower_bounds) lbs[b.method] = b.value, when[b.method] = b.seconds;
  nlohmann::json route = nullptr;  // null: the route bound did not run
  if (r.route)
    route = {{"probes", r.route->probes},
             {"proofs", r.route->proofs},
             {"columns", r.route->columns},
             {"pricings", r.route->pricings},
             {"labels", r.route->labels},
             {"pricing_exact", r.route->pricing_exact},
             {"covered_at", std::isfinite(r.route->covered_at) ? nlohmann::json(r.route->covered_at)
                                                               : nlohmann::json(nullptr)},
             {"status", std::string(to_string(r.route->status))}};
  return {{"lower_bound", r.lower_bound},
          {"upper_bound", r.upper_bound},
          {"gap", r.gap},
          {"status", std::string(to_string(r.status))},
          {"method", r.lower_method},
          {"upper_method", r.upper_method},
          {"lower_bounds", lbs},
          {"lower_bound_seconds", when},
          {"vehicle_times", r.evaluation.vehicle_times},
          {"bc_nodes", r.bc_nodes},
          {"route", route},
          {"seconds", r.seconds},
          {"upper_seconds", r.upper_seconds},
          {"lower_seconds", r.lower_seconds}};
}

void run(const BoundFlags& f) {
  // --time-limit covers the whole command, reading the input included (a 2 000-node TSPLIB
  // file's matrices take a while to build).
  const Termination stop =
      Termination::after_seconds(f.options.time_limit) || Termination::interrupted();
  if (f.tsplib.empty() == f.instance.empty())
    throw UsageError("bound", "give a cell INSTANCE or --tsplib FILE (one of them)");
  std::optional<Instance> cell;
  std::optional<TsplibInstance> tsp;
  std::optional<RoutingProblem> problem;
  std::string name;
  int vehicles = 0;
  if (!f.instance.empty()) {
    cell = Instance::load(f.instance);
    vehicles = cell->num_arms();
    problem = relaxation_of(*cell);
    name = cell->name();
  } else {
    if (f.vehicles < 2) throw UsageError("--vehicles", "must be >= 2");
    tsp = read_tsplib(f.tsplib);
    if (tsp->x.size() < 2) throw TsplibError(f.tsplib, "has no task");
    problem = routing_from_tsplib(*tsp, f.vehicles);
    name = tsp->name;
    vehicles = f.vehicles;
  }
  const RoutingProblem& p = *problem;
  validate_options(f.options);
  if (f.collisions && !cell) throw UsageError("--collisions", "needs a cell INSTANCE");
  // With --collisions the relaxation's bounds get their share first, the collision LP the rest.
  BoundOptions relaxed = f.options;
  if (f.collisions) relaxed.time_limit *= 1.0 - f.collision_share;
  const auto t0 = std::chrono::steady_clock::now();
  const BoundReport r =
      compute_bounds(p, relaxed, Termination::after_seconds(relaxed.time_limit) || stop);
  nlohmann::json j = report_json(r);
  j["instance"] = name;
  j["vehicles"] = vehicles;
  std::optional<CollisionBoundResult> collision;
  double plan_bound = r.lower_bound;  // with --collisions: the best bound on every plan
  std::string plan_method = r.lower_method;
  if (f.collisions) {
    RelationOptions relation;  // the defaults (the relation cache, all cores), within the limit
    relation.time_limit = f.options.time_limit;
    const LoadedCell loaded = load_cell(*cell, relation);
    const double start =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    collision = collision_bound(*cell, *loaded.conflicts, r.tours, f.options.branch_and_cut, stop);
    if (collision->bound > plan_bound)
      plan_bound = collision->bound, plan_method = collision->method;
    j["collision"] = {
        {"lower_bound", collision->bound},
        {"method", collision->method},
        {"lp_bound", collision->lp.bound},
        {"lp_status", std::string(to_string(collision->lp.status))},
        {"rounds", collision->lp.rounds},
        {"cuts", collision->lp.cuts},
        {"clique_cuts", collision->clique_cuts},
        {"bc_nodes", collision->bc ? collision->bc->nodes : 0},
        {"bc_status", collision->bc ? nlohmann::json(std::string(to_string(collision->bc->status)))
                                    : nlohmann::json(nullptr)},
        {"cap", collision->cap},
        {"seconds", collision->seconds}};
    j["lower_bounds"]["conflict_clique_lp"] = collision->lp.bound;
    j["lower_bound_seconds"]["conflict_clique_lp"] = start + collision->lp_seconds;
    if (collision->bc) {
      j["lower_bounds"]["conflict_clique_bc"] = collision->bc->lower_bound;
      j["lower_bound_seconds"]["conflict_clique_bc"] = start + collision->seconds;
    }
    j["plan_lower_bound"] = plan_bound;
    j["plan_lower_method"] = plan_method;
  }
  if (!f.out.empty()) {
    nlohmann::json t = j;
    t["tours"] = r.tours.tours;  // task indices (0-based)
    nlohmann::json named = nlohmann::json::array();
    for (std::size_t k = 0; k < r.tours.tours.size(); ++k) {
      nlohmann::json seq = nlohmann::json::array();
      if (cell) {  // the arm's tour as task ids, home implicit at both ends
        for (int task : r.tours.tours[k])
          seq.push_back(cell->tasks()[static_cast<std::size_t>(task)].id);
      } else {  // TSPLIB nodes: task i is node i + 2, the depot node 1
        seq.push_back(1);
        for (int task : r.tours.tours[k]) seq.push_back(task + 2);
        seq.push_back(1);
      }
      named.push_back(seq);
    }
    t[cell ? "task_id_tours" : "tsplib_node_tours"] = named;
    write_file_atomic(f.out, t.dump(2) + "\n");
  }
  if (f.json) {
    print_json(j);
    return;
  }
  std::printf("%s, %d vehicles: lower bound %.4f (%s), upper bound %.4f, gap %.3f %%, %s, %.1f s\n",
              name.c_str(), vehicles, r.lower_bound, r.lower_method.c_str(), r.upper_bound,
              100.0 * r.gap, std::string(to_string(r.status)).c_str(), r.seconds);
  for (const auto& b : r.lower_bounds) std::printf("  %-16s %.4f\n", b.method.c_str(), b.value);
  if (collision) {
    std::printf("with collisions: lower bound %.4f on every plan (%s), %.1f s\n", plan_bound,
                plan_method.c_str(), collision->seconds);
    std::printf("  %-18s %.4f (%d rounds, %d clique cuts)\n", "conflict_clique_lp",
                collision->lp.bound, collision->lp.rounds, collision->clique_cuts);
    if (collision->bc)
      std::printf("  %-18s %.4f (%ld nodes, %s)\n", "conflict_clique_bc",
                  collision->bc->lower_bound, collision->bc->nodes,
                  std::string(to_string(collision->bc->status)).c_str());
  }
}

const CommandRegistrar reg{
    50, [](CLI::App& app) {
      auto f = std::make_shared<BoundFlags>();
      auto* sub = app.add_subcommand(
          "bound", "proven lower / heuristic upper bounds of the collision-free relaxation");
      sub->add_option("instance", f->instance,
                      "cell instance: its collision-free relaxation (model.md section 5)");
      sub->add_option("--tsplib", f->tsplib, "TSPLIB file (EUC_2D; node 1 = shared depot)");
      sub->add_option("--vehicles", f->vehicles, "number of identical vehicles (>= 2)")
          ->capture_default_str();
      add_options(sub, f->options.table());
      sub->add_flag("--collisions", f->collisions,
                    "a cell: also the bound that counts collisions (LP with conflict-clique cuts)");
      sub->add_option("--collision-share", f->collision_share,
                      "with --collisions: share of the time limit for it (the rest: the "
                      "relaxation's bounds)")
          ->check(CLI::Range(0.0, 0.95))
          ->capture_default_str();
      sub->add_flag("--json", f->json, "machine-readable output");
      sub->add_option("--out", f->out, "write the report and the tours (JSON) to this file");
      interruptible(sub, [f] { run(*f); });
    }};

}  // namespace
}  // namespace duet::app
