#include "bench/bounds_bench.hpp"

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "model/tsplib.hpp"
#include "solvers/bounds/bounds.hpp"

namespace duet::bench {
namespace {

void run_all(const BoundsBenchOptions& f) {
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

}  // namespace

void run_bounds_bench(const BoundsBenchOptions& f) {
  run_all(f);
}

}  // namespace duet::bench
