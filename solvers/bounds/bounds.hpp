#pragma once
// Proven bounds for the routing relaxation in one call: the heuristic's upper bound (with
// its tours), then every lower bound (round trip, dedicated tasks, LP with exact GSEC
// separation, branch and cut), reporting the best of each and where it came from.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/options.hpp"
#include "core/status.hpp"
#include "core/termination.hpp"
#include "model/routing.hpp"
#include "solvers/bounds/route_bound.hpp"

namespace duet {

struct BoundOptions {
  double time_limit = 60.0;  // seconds for everything; branch and cut gets what is left
  std::uint64_t seed = 1;
  // 20 000: at 10 000 the heuristic alone left eil76 with 2 vehicles, seed 2, at 281.596
  // (0.26 % above the optimum), and a 30 s run then counted on branch and cut to find it.
  long heuristic_iterations = 20000;
  int heuristic_runs = 2;  // run k seeded by derive_seed(seed, "run k"); the best is kept
  int threads = 1;         // heuristic runs at once (each deterministic by its seed)
  bool branch_and_cut = true;
  // The route bound (route_bound.hpp) before branch and cut, with at most this share of the
  // time left, and no more than the larger of 20 s and 30 % of it; 0 switches it off. With two
  // vehicles it runs only when asked (route_two).
  double route_share = 0.8;
  bool route_two = false;
  // Nor beyond this many tasks per vehicle: there the pricing's labelling does not finish (the
  // 150- and 200-task cells with three and four arms proved nothing in 60 s).
  int route_tasks_per_vehicle = 40;

  OptionTable table() {
    return OptionTable("bound")
        .number("time_limit", time_limit, "seconds in all", 0.0, 1e9, true, false, "s")
        .integer("seed", seed, "heuristic seed")
        .integer("iterations", heuristic_iterations, "heuristic iterations per run", 0, 1e12)
        .integer("heuristic_runs", heuristic_runs, "heuristic runs (the best is kept)", 1, 1000)
        .integer("threads", threads, "heuristic runs in parallel", 1, 256)
        .flag("branch_and_cut", branch_and_cut, "branch and cut after the LP bound")
        .number("route_share", route_share,
                "share of the time left for the route bound (and at most max(20 s, 30 % of it))",
                0.0, 1.0)
        .flag("route_two", route_two, "the route bound with two vehicles too")
        .integer("route_tasks_per_vehicle", route_tasks_per_vehicle,
                 "no route bound beyond this many tasks per vehicle", 0, 1e9);
  }
};

struct NamedBound {
  std::string method;
  double value = 0.0;
  double seconds = 0.0;  // when its method ended, from the call's start
};

struct BoundReport {
  double lower_bound = 0.0;              // the best proven lower bound
  std::string lower_method;              // which method proved it
  std::vector<NamedBound> lower_bounds;  // every method's bound, in the order computed
  double upper_bound = 0.0;              // makespan of `tours`, re-evaluated
  std::string upper_method;              // "heuristic" or "branch_and_cut"
  RoutingSolution tours;
  RoutingEvaluation evaluation;
  double gap = 0.0;                            // (UB - LB) / UB, 0 when UB = 0
  SolveStatus status = SolveStatus::Feasible;  // Optimal when the gap is closed
  long bc_nodes = 0;
  std::optional<RouteBoundResult> route;  // the route bound's run, when it ran
  double seconds = 0.0;
  double upper_seconds = 0.0;  // when `tours` were found, from the call's start
  double lower_seconds = 0.0;  // when `lower_bound` was proven (its method ended)
};

BoundReport compute_bounds(const RoutingProblem& p, const BoundOptions& options = {},
                           const Termination& stop = {});

}  // namespace duet
