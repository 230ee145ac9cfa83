// duet bench-bounds: the routing bounds on mTSPLib (eil51, berlin52, 2 vehicles, optionally
// 3), as a Markdown table. Published min-max values (exact Euclidean, depot node 1, two
// vehicles) are shown for reference only; nothing is computed from them.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/command.hpp"
#include "model/tsplib.hpp"
#include "solvers/bounds/bounds.hpp"

namespace duet::app {
namespace {

struct BenchFlags {
  double time_limit = 60.0;
  std::string dir = "instances/tsplib";
  bool three = false;
  std::uint64_t seed = 1;
};

void run(const BenchFlags& f) {
  struct Case {
    std::string name;
    int vehicles;
    const char* published;
  };
  std::vector<Case> cases{{"eil51", 2, "222.73 (optimal)"},
                          {"berlin52", 2, "4110.21 (best known)"}};
  if (f.three) {
    cases.push_back({"eil51", 3, "-"});
    cases.push_back({"berlin52", 3, "-"});
  }
  std::printf(
      "| instance | vehicles | LB | UB | gap | seconds | status | LB method | B&C nodes | "
      "published |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& c : cases) {
    const TsplibInstance inst = read_tsplib(f.dir + "/" + c.name + ".tsp");
    const RoutingProblem p = routing_from_tsplib(inst, c.vehicles);
    BoundOptions o;
    o.time_limit = f.time_limit;
    o.seed = f.seed;
    const BoundReport r = compute_bounds(p, o, Termination::interrupted());
    std::printf("| %s | %d | %.2f | %.2f | %.2f %% | %.1f | %s | %s | %ld | %s |\n", c.name.c_str(),
                c.vehicles, r.lower_bound, r.upper_bound, 100.0 * r.gap, r.seconds,
                std::string(to_string(r.status)).c_str(), r.lower_method.c_str(), r.bc_nodes,
                c.published);
    std::fflush(stdout);
    if (r.status == SolveStatus::Interrupted) break;  // the row shows it; exit 5 (main.cpp)
  }
}

const CommandRegistrar reg{
    91, [](CLI::App& app) {
      auto f = std::make_shared<BenchFlags>();
      auto* sub = app.add_subcommand("bench-bounds", "routing bounds on mTSPLib (Markdown table)");
      sub->add_option("--time-limit", f->time_limit, "seconds per instance")->capture_default_str();
      sub->add_option("--dir", f->dir, "folder with eil51.tsp and berlin52.tsp")
          ->capture_default_str();
      sub->add_flag("--three", f->three, "also 3 vehicles");
      sub->add_option("--seed", f->seed, "heuristic seed")->capture_default_str();
      interruptible(sub, [f] { run(*f); });
    }};

}  // namespace
}  // namespace duet::app
