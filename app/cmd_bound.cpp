// duet bound: proven lower and heuristic upper bounds for the collision-free relaxation
// (min-max multi-vehicle routing). For now the relaxation is read from a TSPLIB file
// (--tsplib, node 1 the shared depot, mTSPLib reading); the positional cell INSTANCE is
// reserved for the cell layer, which will build the RoutingProblem from the cell.
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "app/command.hpp"
#include "app/common.hpp"
#include "model/tsplib.hpp"
#include "solvers/bounds/bounds.hpp"

namespace duet::app {
namespace {

struct BoundFlags {
  std::string instance;
  std::string tsplib;
  int vehicles = 2;
  double time_limit = 60.0;
  std::uint64_t seed = 1;
  long iterations = 4000;
  bool no_branch_and_cut = false;
  bool json = false;
  std::string out;
};

nlohmann::json report_json(const BoundReport& r) {
  nlohmann::json lbs = nlohmann::json::object();
  for (const auto& b : r.lower_bounds) lbs[b.method] = b.value;
  return {{"lower_bound", r.lower_bound},
          {"upper_bound", r.upper_bound},
          {"gap", r.gap},
          {"status", std::string(to_string(r.status))},
          {"method", r.lower_method},
          {"upper_method", r.upper_method},
          {"lower_bounds", lbs},
          {"vehicle_times", r.evaluation.vehicle_times},
          {"bc_nodes", r.bc_nodes},
          {"seconds", r.seconds}};
}

void run(const BoundFlags& f) {
  if (f.tsplib.empty()) {
    if (!f.instance.empty())
      throw std::runtime_error("bound: cell instances are not wired yet; use --tsplib FILE");
    throw std::runtime_error("bound: give --tsplib FILE");
  }
  if (f.vehicles < 2) throw std::runtime_error("bound: --vehicles must be >= 2");
  if (!(f.time_limit > 0)) throw std::runtime_error("bound: --time-limit must be > 0");
  const TsplibInstance inst = read_tsplib(f.tsplib);
  if (inst.x.size() < 2) throw std::runtime_error("bound: " + f.tsplib + " has no task");
  const RoutingProblem p = routing_from_tsplib(inst, f.vehicles);
  BoundOptions o;
  o.time_limit = f.time_limit;
  o.seed = f.seed;
  o.heuristic_iterations = f.iterations;
  o.branch_and_cut = !f.no_branch_and_cut;
  const BoundReport r = compute_bounds(p, o, Termination::interrupted());
  nlohmann::json j = report_json(r);
  j["instance"] = inst.name;
  j["vehicles"] = f.vehicles;
  if (!f.out.empty()) {
    nlohmann::json t = j;
    t["tours"] = r.tours.tours;  // task indices: task i is TSPLIB node i + 2
    nlohmann::json nodes = nlohmann::json::array();
    for (const auto& tour : r.tours.tours) {
      nlohmann::json seq = nlohmann::json::array({1});
      for (int task : tour) seq.push_back(task + 2);
      seq.push_back(1);
      nodes.push_back(seq);
    }
    t["tsplib_node_tours"] = nodes;
    write_file_atomic(f.out, t.dump(2) + "\n");
  }
  if (f.json) {
    print_json(j);
    return;
  }
  std::printf("%s, %d vehicles: lower bound %.4f (%s), upper bound %.4f, gap %.3f %%, %s, %.1f s\n",
              inst.name.c_str(), f.vehicles, r.lower_bound, r.lower_method.c_str(), r.upper_bound,
              100.0 * r.gap, std::string(to_string(r.status)).c_str(), r.seconds);
  for (const auto& b : r.lower_bounds) std::printf("  %-16s %.4f\n", b.method.c_str(), b.value);
}

const CommandRegistrar reg{
    50, [](CLI::App& app) {
      auto f = std::make_shared<BoundFlags>();
      auto* sub = app.add_subcommand(
          "bound", "proven lower / heuristic upper bounds of the collision-free relaxation");
      sub->add_option("instance", f->instance, "cell instance (not wired yet; use --tsplib)");
      sub->add_option("--tsplib", f->tsplib, "TSPLIB file (EUC_2D; node 1 = shared depot)");
      sub->add_option("--vehicles", f->vehicles, "number of identical vehicles (>= 2)")
          ->capture_default_str();
      sub->add_option("--time-limit", f->time_limit, "seconds in all")->capture_default_str();
      sub->add_option("--seed", f->seed, "heuristic seed")->capture_default_str();
      sub->add_option("--iterations", f->iterations, "heuristic iterations per run")
          ->capture_default_str();
      sub->add_flag("--no-branch-and-cut", f->no_branch_and_cut, "only LP and simple bounds");
      sub->add_flag("--json", f->json, "machine-readable output");
      sub->add_option("--out", f->out, "write the report and the tours (JSON) to this file");
      sub->callback([f] { run(*f); });
    }};

}  // namespace
}  // namespace duet::app
