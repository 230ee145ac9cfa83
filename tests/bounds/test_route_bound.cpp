// The route bound and its pricing against brute force: every elementary route enumerated, and
// the optimum of small instances enumerated.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <limits>
#include <string>
#include <vector>

#include <CoinPackedVector.hpp>
#include <OsiClpSolverInterface.hpp>

#include "core/rng.hpp"
#include "model/routing.hpp"
#include "model/tsplib.hpp"
#include "solvers/bounds/heuristic.hpp"
#include "solvers/bounds/lower_bounds.hpp"
#include "solvers/bounds/route_bound.hpp"
#include "solvers/bounds/route_pricing.hpp"

using namespace duet;

namespace {

// Symmetric matrices, non-metric where `metric` is false, random eligibility and work.
RoutingProblem random_problem(Rng& rng, int n, int K, bool metric, bool identical) {
  std::vector<double> x(static_cast<std::size_t>(n + 1)), y(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = rng.uniform(0.0, 100.0);
    y[i] = rng.uniform(0.0, 100.0);
  }
  std::vector<VehicleData> vs(static_cast<std::size_t>(K));
  for (std::size_t k = 0; k < vs.size(); ++k) {
    auto& v = vs[k];
    if (identical && k > 0) {
      v = vs[0];
      continue;
    }
    v.travel.assign(x.size(), std::vector<double>(x.size(), 0.0));
    for (std::size_t a = 0; a < x.size(); ++a)
      for (std::size_t b = a + 1; b < x.size(); ++b) {
        double d = std::hypot(x[a] - x[b], y[a] - y[b]);
        if (!metric && rng.chance(0.3)) d *= 4.0;  // breaks the triangle inequality
        v.travel[a][b] = v.travel[b][a] = d;
      }
    v.eligible.assign(static_cast<std::size_t>(n), true);
  }
  if (!identical)
    for (int t = 0; t < n; ++t)
      if (rng.chance(0.4)) {
        const int keep = rng.index(K);
        for (int k = 0; k < K; ++k)
          if (k != keep && rng.chance(0.5))
            vs[static_cast<std::size_t>(k)].eligible[static_cast<std::size_t>(t)] = false;
      }
  std::vector<double> work(static_cast<std::size_t>(n));
  for (auto& w : work) w = rng.chance(0.3) ? 0.0 : rng.uniform(0.0, 15.0);
  return RoutingProblem(std::move(vs), std::move(work), identical);
}

// The largest prize of an elementary route of vehicle k with duration <= budget, every
// ordered subset of its tasks tried; durations either on the matrix as driven (the real
// routes) or on the network's closure.
double brute_force_prize(const RoutingProblem& p, const RouteNetwork& net, int k,
                         const std::vector<double>& prize, double budget, bool on_closure) {
  const int m = net.size();
  double best = 0.0;
  std::vector<int> route;
  std::vector<char> used(static_cast<std::size_t>(m), 0);
  auto leg = [&](int a, int b) {  // local nodes
    if (on_closure) return net.dist(a, b);
    const int na = a == 0 ? 0 : net.task(a) + 1, nb = b == 0 ? 0 : net.task(b) + 1;
    return p.travel(k, na, nb);
  };
  auto rec = [&](auto&& self, int at, double time, double value) -> void {
    if (time + leg(at, 0) <= budget) best = std::max(best, value);
    for (int l = 1; l < m; ++l) {
      if (used[static_cast<std::size_t>(l)]) continue;
      const double t = time + leg(at, l) + net.work(l);
      if (t > budget) continue;  // times only grow
      used[static_cast<std::size_t>(l)] = 1;
      self(self, l, t, value + prize[static_cast<std::size_t>(net.task(l))]);
      used[static_cast<std::size_t>(l)] = 0;
    }
  };
  rec(rec, 0, 0.0, 0.0);
  return best;
}

// Optimal makespan by enumeration (every assignment, every order).
double brute_force_optimum(const RoutingProblem& p) {
  const int n = p.num_tasks(), K = p.num_vehicles();
  double best = std::numeric_limits<double>::infinity();
  RoutingSolution s;
  s.tours.assign(static_cast<std::size_t>(K), {});
  auto rec = [&](auto&& self, int t) -> void {
    if (t == n) {
      RoutingSolution c = s;
      double mk = 0.0;
      for (int k = 0; k < K; ++k) {
        auto& tour = c.tours[static_cast<std::size_t>(k)];
        std::sort(tour.begin(), tour.end());
        double bk = std::numeric_limits<double>::infinity();
        do bk = std::min(bk, vehicle_time(p, k, tour));
        while (std::next_permutation(tour.begin(), tour.end()));
        mk = std::max(mk, bk);
      }
      best = std::min(best, mk);
      return;
    }
    for (int k = 0; k < K; ++k) {
      if (!p.eligible(k, t)) continue;
      s.tours[static_cast<std::size_t>(k)].push_back(t);
      self(self, t + 1);
      s.tours[static_cast<std::size_t>(k)].pop_back();
    }
  };
  rec(rec, 0);
  return best;
}

// The route LP at target T with every route written out: per vehicle and task subset its
// shortest tour on the closure (Held-Karp), a column if within T; min t over covers.
double route_lp(const RoutingProblem& p, double T) {
  const int n = p.num_tasks(), K = p.num_vehicles();
  OsiClpSolverInterface si;
  si.messageHandler()->setLogLevel(0);
  const double inf = si.getInfinity();
  for (int t = 0; t < n; ++t) si.addRow(CoinPackedVector(), 1.0, inf);
  for (int k = 0; k < K; ++k) si.addRow(CoinPackedVector(), 0.0, inf);
  CoinPackedVector tcol;
  for (int k = 0; k < K; ++k) tcol.insert(n + k, 1.0);
  si.addCol(tcol, 0.0, inf, 1.0);
  const int full = 1 << n;
  for (int k = 0; k < K; ++k) {
    const auto net = RouteNetwork::build(p, k);
    std::vector<int> local(static_cast<std::size_t>(n), -1);
    for (int l = 1; l < net->size(); ++l) local[static_cast<std::size_t>(net->task(l))] = l;
    const double big = std::numeric_limits<double>::infinity();
    std::vector<double> dp(static_cast<std::size_t>(full * n), big);
    for (int t = 0; t < n; ++t)
      if (local[static_cast<std::size_t>(t)] > 0)
        dp[static_cast<std::size_t>((1 << t) * n + t)] =
            net->dist(0, local[static_cast<std::size_t>(t)]) + p.work(t);
    for (int mask = 1; mask < full; ++mask) {
      double best = big;
      for (int last = 0; last < n; ++last) {
        const double v = dp[static_cast<std::size_t>(mask * n + last)];
        if (v == big) continue;
        const int ll = local[static_cast<std::size_t>(last)];
        best = std::min(best, v + net->dist(ll, 0));
        for (int nx = 0; nx < n; ++nx) {
          if ((mask >> nx & 1) || local[static_cast<std::size_t>(nx)] < 0) continue;
          auto& w = dp[static_cast<std::size_t>((mask | 1 << nx) * n + nx)];
          w = std::min(w, v + net->dist(ll, local[static_cast<std::size_t>(nx)]) + p.work(nx));
        }
      }
      if (!(best <= T)) continue;
      CoinPackedVector col;
      for (int t = 0; t < n; ++t)
        if (mask >> t & 1) col.insert(t, 1.0);
      col.insert(n + k, -1.0);
      si.addCol(col, 0.0, inf, 0.0);
    }
  }
  si.initialSolve();
  return si.isProvenOptimal() ? si.getObjValue() : inf;  // infeasible: some task has no route
}

}  // namespace

TEST_CASE("route pricing: never below the best route, exact where it says so (brute force)",
          "[bounds][fast]") {
  Rng rng(2027);
  int exact_checks = 0, relaxed_above = 0;
  for (int trial = 0; trial < 160; ++trial) {
    const int n = 3 + rng.index(5);  // 3-7 tasks
    const int K = 1 + rng.index(2);
    const RoutingProblem p = random_problem(rng, n, K, rng.chance(0.5), false);
    const int k = rng.index(K);
    const auto net = RouteNetwork::build(p, k);
    REQUIRE(net);
    std::vector<double> prize(static_cast<std::size_t>(n));
    for (auto& v : prize) v = rng.chance(0.2) ? 0.0 : rng.uniform(0.0, 1.0);
    const double budget = rng.uniform(60.0, 400.0);
    const double floor = rng.chance(0.5) ? 0.0 : rng.uniform(0.0, 1.5);
    const double real = brute_force_prize(p, *net, k, prize, budget, false);
    const double closed = brute_force_prize(p, *net, k, prize, budget, true);
    REQUIRE(closed >= real - 1e-12);  // the closure only shortens
    struct Variant {
      const char* name;
      int ng;
      bool bidirectional;
      long max_labels;
    };
    const Variant variants[] = {{"ng-8 best first", 8, false, 200000},
                                {"ng-2 best first", 2, false, 200000},
                                {"elementary best first", 0, false, 200000},
                                {"ng-2 bidirectional", 2, true, 200000},
                                {"elementary bidirectional", 0, true, 200000},
                                {"ng-2, 3 labels", 2, false, 3},
                                {"elementary bidirectional, 4 labels", 0, true, 4}};
    for (const Variant& v : variants) {
      INFO("trial " << trial << ", " << v.name << ", n " << n << ", budget " << budget << ", floor "
                    << floor);
      PricingOptions o;
      o.ng = v.ng;
      o.bidirectional = v.bidirectional;
      o.max_labels = v.max_labels;
      const PricingResult r = price_routes(*net, prize, budget, floor, o);
      // The proof's requirement: an upper bound on every route within the budget.
      CHECK(r.upper >= std::max(floor, closed) - 1e-9);
      if (r.exact && v.ng == 0) {  // elementary and finished: the exact maximum
        CHECK(r.upper <= std::max(floor, closed) + 1e-9);
        ++exact_checks;
      }
      if (r.upper > std::max(floor, closed) + 1e-9) ++relaxed_above;
      for (const PricedRoute& route : r.routes) {
        CHECK(route.duration <= budget * (1 + 1e-12) + 1e-12);
        CHECK(route.prize > floor);
        double value = 0.0;
        std::vector<int> locals;
        for (int t : route.tasks) {
          REQUIRE(p.eligible(k, t));
          value += prize[static_cast<std::size_t>(t)];
        }
        CHECK(std::abs(value - route.prize) <= 1e-9);
        if (v.ng == 0) CHECK(route.prize <= closed + 1e-9);  // elementary: a real route's
      }
    }
  }
  CHECK(exact_checks >= 200);
  // The relaxations (ng-2 revisits, label limits) do give bounds above the maximum at times.
  CHECK(relaxed_above > 0);
}

TEST_CASE("route bound: never above the optimum of enumerated instances", "[bounds]") {
  Rng rng(99);
  int above_lp = 0, instances = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 5 + rng.index(3);  // 5-7 tasks
    const int K = 2 + rng.index(2);
    const bool identical = trial % 2 == 0;
    const RoutingProblem p = random_problem(rng, n, K, identical || rng.chance(0.5), identical);
    const double opt = brute_force_optimum(p);
    const double lp = lp_bound(p, opt * (1 + 1e-9) + 1e-9).bound;
    for (int ng : {8, 0}) {
      RouteBoundOptions o;
      o.pricing.ng = ng;
      const RouteBoundResult r = route_bound(p, 0.0, opt, {}, o);
      INFO("trial " << trial << " n " << n << " K " << K << " ng " << ng << " opt " << opt);
      CHECK(r.bound <= opt * (1 + 1e-9));
      CHECK(r.status == SolveStatus::Optimal);  // the bisection converged
      CHECK(r.pricing_exact);
      if (ng == 0) {
        ++instances;
        if (r.bound > lp * (1 + 1e-6)) ++above_lp;
      }
    }
  }
  // Whole routes see what the two-index LP averages away: on most instances the route bound is
  // the stronger (measured when this test was written: 35 of 40).
  CHECK(above_lp >= 30);
}

TEST_CASE("route bound: eil51 with 5 vehicles, above every other bound, below the best known",
          "[bounds]") {
  const RoutingProblem p = routing_from_tsplib(
      read_tsplib(std::string(DUET_SOURCE_DIR) + "/instances/tsplib/eil51.tsp"), 5);
  HeuristicOptions ho;
  ho.iterations = 2000;
  const HeuristicResult h = solve_heuristic(p, ho);
  const double round_trip = round_trip_bound(p);  // 112.07, the best bound before this one
  RouteBoundOptions o;
  o.precision = 2e-3;
  const auto start = std::chrono::steady_clock::now();
  const RouteBoundResult r = route_bound(p, round_trip, h.evaluation.makespan, h.solution, o,
                                         Termination::after_seconds(60));
  INFO("bound " << r.bound << " after "
                << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
                << " s, " << r.probes << " probes, " << r.columns << " columns");
  CHECK(r.bound <= 118.13 + 0.005);  // the literature's best known
  CHECK(r.bound >= 116.0);           // 1.8 % below it (the round trip: 5.1 %)
  CHECK(r.proofs >= 1);
}

TEST_CASE("route bound: column generation reaches the route LP written out in full", "[bounds]") {
  // With elementary pricing the bisection's result is where the full route LP's value crosses
  // 1: just below it the LP proves the target infeasible, just above it no longer.
  Rng rng(4242);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 5 + rng.index(3);
    const int K = 2 + rng.index(2);
    const RoutingProblem p = random_problem(rng, n, K, true, false);
    const double opt = brute_force_optimum(p);
    RouteBoundOptions o;
    o.pricing.ng = 0;
    o.precision = 1e-5;
    const RouteBoundResult r = route_bound(p, 0.0, opt, {}, o);
    INFO("trial " << trial << " n " << n << " K " << K << " opt " << opt << " bound " << r.bound);
    REQUIRE(r.status == SolveStatus::Optimal);
    CHECK(route_lp(p, r.bound * (1 - 1e-4)) > 1.0);
    if (r.bound < opt * (1 - 1e-4)) CHECK(route_lp(p, r.bound * (1 + 1e-4)) <= 1.0 + 1e-9);
  }
}
