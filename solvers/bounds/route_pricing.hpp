#pragma once
// The pricing problem of the route bound (route_bound.hpp): given a prize per task and a time
// budget T, the largest prize of one vehicle's elementary route (depot, some of its eligible
// tasks, depot) of duration <= T. It is an orienteering problem (NP-hard); solved here by a
// best-first labelling algorithm for the elementary shortest path with a resource (Feillet,
// Dejax, Gendreau and Gueguen 2004, Networks 44), on the shortest-path closure of the vehicle's
// matrix, with
//   - dominance on (node, time, prize, visited-or-unreachable set): Feillet et al.'s rule;
//   - a completion bound: a fractional knapsack over the tasks still reachable, each costing its
//     work plus twice its half-nearest-neighbour distance (papers/bounds.md, "The route bound").
// The answer is an UPPER bound on that largest prize whether or not the labelling finishes (a
// label limit or `stop` leaves the best open label's completion bound in it), which is all the
// route bound's proof needs.
#include <optional>
#include <vector>

#include "core/termination.hpp"
#include "model/routing.hpp"

namespace duet {

// One vehicle's view of the problem, built once: its depot (local node 0) and eligible tasks,
// the shortest-path closure of its (symmetrized, smaller direction) matrix, the work times.
// On the closure every route is at most as long as on the matrix, and dropping a task from a
// route never lengthens it, so the routes priced here relax the vehicle's routes.
class RouteNetwork {
 public:
  // nullopt when `stop` fires during the O(m^3) closure.
  static std::optional<RouteNetwork> build(const RoutingProblem& p, int k,
                                           const Termination& stop = {});
  [[nodiscard]] int size() const { return static_cast<int>(task_.size()); }  // depot + tasks
  [[nodiscard]] int task(int local) const { return task_[static_cast<std::size_t>(local)]; }
  [[nodiscard]] double dist(int a, int b) const {
    return dist_[static_cast<std::size_t>(a) * task_.size() + static_cast<std::size_t>(b)];
  }
  [[nodiscard]] double work(int local) const { return work_[static_cast<std::size_t>(local)]; }
  // Duration of the route through these local nodes (not the depot), on the closure.
  [[nodiscard]] double duration(const std::vector<int>& locals) const;

 private:
  std::vector<int> task_;  // local -> task (-1 for the depot)
  std::vector<double> dist_;
  std::vector<double> work_;
};

struct PricedRoute {
  std::vector<int> tasks;  // problem task indices, in visiting order (an ng-route may repeat one)
  double duration = 0.0;   // on the closure
  double prize = 0.0;
};

struct PricingOptions {
  long max_labels = 200000;    // labels created before the labelling stops with a bound
  int max_routes = 60;         // routes returned (the best first)
  int ng = 8;                  // ng-route neighbourhood: the nearest tasks a route remembers
  bool bidirectional = false;  // halves joined (exact searches); false: best first (quick ones)
};

struct PricingResult {
  // >= the prize of every elementary route of duration <= budget, and >= `floor`.
  double upper = 0.0;
  bool exact = false;  // the labelling finished: upper = max(floor, the best route's prize)
  std::vector<PricedRoute> routes;  // prize > floor, best first
  long labels = 0;
};

// prize: one entry per problem task (>= 0; tasks outside the network are ignored). Labels
// whose completion bound is at most max(floor, best prize found) are pruned: routes of prize
// <= floor are not wanted (a column with them has no negative reduced cost).
PricingResult price_routes(const RouteNetwork& net, const std::vector<double>& prize, double budget,
                           double floor, const PricingOptions& options = {},
                           const Termination& stop = {});

}  // namespace duet
