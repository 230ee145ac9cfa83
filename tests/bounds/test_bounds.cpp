// Bounds of the routing relaxation against exhaustive enumeration, and the TSPLIB reader.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "model/generators.hpp"
#include "model/relaxation.hpp"
#include "model/routing.hpp"
#include "model/tsplib.hpp"
#include "solvers/bounds/bounds.hpp"
#include "solvers/bounds/branch_and_cut.hpp"
#include "solvers/bounds/heuristic.hpp"
#include "solvers/bounds/lagrangian.hpp"
#include "solvers/bounds/lower_bounds.hpp"

using namespace duet;

namespace {

const std::string kTsplib = std::string(DUET_SOURCE_DIR) + "/instances/tsplib/";

// Optimal makespan and optimal summed vehicle time by enumeration: Held-Karp per vehicle
// and subset, then every assignment.
struct Optima {
  double makespan;
  double sum;
};
Optima enumerate_optima(const RoutingProblem& p) {
  const int n = p.num_tasks(), K = p.num_vehicles();
  const int full = 1 << n;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> time(static_cast<std::size_t>(K),
                                        std::vector<double>(static_cast<std::size_t>(full), inf));
  for (int k = 0; k < K; ++k) {
    std::vector<double> dp(static_cast<std::size_t>(full * n), inf);
    for (int t = 0; t < n; ++t)
      dp[static_cast<std::size_t>((1 << t) * n + t)] = p.travel(k, 0, t + 1);
    for (int mask = 1; mask < full; ++mask)
      for (int last = 0; last < n; ++last) {
        const double v = dp[static_cast<std::size_t>(mask * n + last)];
        if (!(mask >> last & 1) || v == inf) continue;
        for (int nx = 0; nx < n; ++nx) {
          if (mask >> nx & 1) continue;
          auto& w = dp[static_cast<std::size_t>((mask | 1 << nx) * n + nx)];
          w = std::min(w, v + p.travel(k, last + 1, nx + 1));
        }
      }
    time[static_cast<std::size_t>(k)][0] = 0.0;
    for (int mask = 1; mask < full; ++mask) {
      bool ok = true;
      double work = 0.0;
      for (int t = 0; t < n; ++t)
        if (mask >> t & 1) {
          ok = ok && p.eligible(k, t);
          work += p.work(t);
        }
      if (!ok) continue;
      double best = inf;
      for (int last = 0; last < n; ++last)
        if (mask >> last & 1)
          best = std::min(best,
                          dp[static_cast<std::size_t>(mask * n + last)] + p.travel(k, last + 1, 0));
      time[static_cast<std::size_t>(k)][static_cast<std::size_t>(mask)] = best + work;
    }
  }
  double opt = inf, opt_sum = inf;
  std::vector<int> masks(static_cast<std::size_t>(K), 0);
  auto rec = [&](auto&& self, int t) -> void {
    if (t == n) {
      double mk = 0.0, sum = 0.0;
      for (int k = 0; k < K; ++k) {
        const double tk = time[static_cast<std::size_t>(k)]
                              [static_cast<std::size_t>(masks[static_cast<std::size_t>(k)])];
        mk = std::max(mk, tk);
        sum += tk;
      }
      opt = std::min(opt, mk);
      opt_sum = std::min(opt_sum, sum);
      return;
    }
    for (int k = 0; k < K; ++k) {
      if (!p.eligible(k, t)) continue;
      masks[static_cast<std::size_t>(k)] |= 1 << t;
      self(self, t + 1);
      masks[static_cast<std::size_t>(k)] &= ~(1 << t);
    }
  };
  rec(rec, 0);
  return {opt, opt_sum};
}
double enumerate_optimum(const RoutingProblem& p) {
  return enumerate_optima(p).makespan;
}

// Distinct symmetric non-metric matrices, random eligibility and work.
RoutingProblem random_general(Rng& rng, int n, int K) {
  std::vector<VehicleData> vs(static_cast<std::size_t>(K));
  for (auto& v : vs) {
    v.travel.assign(static_cast<std::size_t>(n + 1),
                    std::vector<double>(static_cast<std::size_t>(n + 1), 0.0));
    for (int a = 0; a <= n; ++a)
      for (int b = a + 1; b <= n; ++b) {
        double d = rng.uniform(1.0, 30.0);
        if (rng.chance(0.3)) d *= 6.0;  // long edges break the triangle inequality
        v.travel[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] =
            v.travel[static_cast<std::size_t>(b)][static_cast<std::size_t>(a)] = d;
      }
    v.eligible.assign(static_cast<std::size_t>(n), true);
  }
  for (int t = 0; t < n; ++t) {
    if (!rng.chance(0.5)) continue;
    const int keep = rng.index(K);  // restrict the task to a random nonempty subset
    for (int k = 0; k < K; ++k)
      if (k != keep && rng.chance(0.6))
        vs[static_cast<std::size_t>(k)].eligible[static_cast<std::size_t>(t)] = false;
  }
  std::vector<double> work(static_cast<std::size_t>(n));
  for (auto& w : work) w = rng.chance(0.3) ? 0.0 : rng.uniform(0.0, 20.0);
  return RoutingProblem(std::move(vs), std::move(work), false);
}

// Identical vehicles on random Euclidean points (exercises symmetry breaking and u = 1).
RoutingProblem random_identical(Rng& rng, int n, int K) {
  TsplibInstance inst;
  for (int i = 0; i <= n; ++i) {
    inst.x.push_back(rng.uniform(0.0, 100.0));
    inst.y.push_back(rng.uniform(0.0, 100.0));
  }
  return routing_from_tsplib(inst, K);
}

void check_against_enumeration(const RoutingProblem& p) {
  const Optima optima = enumerate_optima(p);
  const double opt = optima.makespan;
  const double tol = 1e-7 * std::max(1.0, opt);
  INFO("optimum " << opt << ", n " << p.num_tasks() << ", K " << p.num_vehicles());
  CHECK(round_trip_bound(p) <= opt + tol);
  CHECK(dedicated_tasks_bound(p) <= opt + tol);
  const HeuristicResult h = solve_heuristic(p, {.seed = 7, .iterations = 200});
  CHECK(h.evaluation.makespan >= opt - tol);
  CHECK(evaluate(p, h.solution).makespan == h.evaluation.makespan);
  // The Lagrangian bound's two claims: on the summed travel (the min-sum optimum less the
  // work) and on the makespan.
  double work = 0.0;
  for (int t = 0; t < p.num_tasks(); ++t) work += p.work(t);
  double heuristic_sum = 0.0;
  for (double t : h.evaluation.vehicle_times) heuristic_sum += t;
  const LagrangianResult lag = lagrangian_bound(p, heuristic_sum);
  CHECK(lag.sum_bound + work <= optima.sum + tol);
  CHECK(lag.bound <= opt + tol);
  CHECK(lag.sum_bound > 0.0);
  const LpBoundResult lp = lp_bound(p, h.evaluation.makespan * (1 + 1e-9) + 1e-9);
  CHECK(lp.status == SolveStatus::Optimal);
  CHECK(lp.bound <= opt + tol);
  CHECK(lp.bound >= lp.lp_value - 1e-5 * std::max(1.0, lp.lp_value));  // safe bound is tight
  BranchCutOptions bo;
  bo.time_limit = 20;
  const BranchCutResult bc = branch_and_cut(p, h.solution, bo);
  REQUIRE(bc.status == SolveStatus::Optimal);
  REQUIRE(bc.solution.has_value());
  CHECK(bc.lower_bound <= opt + tol);
  CHECK(bc.lower_bound >= opt - 1e-4 * std::max(1.0, opt));
  CHECK(std::abs(evaluate(p, *bc.solution).makespan - opt) <= tol);
  // From a poor start too: B&C must find the optimum itself.
  const BranchCutResult cold = branch_and_cut(p, std::nullopt, bo);
  REQUIRE(cold.status == SolveStatus::Optimal);
  CHECK(std::abs(cold.upper_bound - opt) <= tol);
}

}  // namespace

TEST_CASE("general instances: bounds agree with enumeration", "[bounds]") {
  Rng rng(2024);
  for (int rep = 0; rep < 24; ++rep) {
    const int K = 2 + rep % 2;
    const int n = 3 + rep % 5;  // 3..7 tasks
    check_against_enumeration(random_general(rng, n, K));
  }
}

TEST_CASE("identical vehicles: symmetry breaking keeps the optimum", "[bounds]") {
  Rng rng(99);
  for (int rep = 0; rep < 12; ++rep) {
    const int K = 2 + rep % 2;
    const int n = 3 + rep % 6;  // 3..8 tasks
    check_against_enumeration(random_identical(rng, n, K));
  }
}

TEST_CASE("four vehicles: every bound against enumeration", "[bounds]") {
  Rng rng(404);
  for (int rep = 0; rep < 8; ++rep) {
    const int n = 3 + rep % 4;  // 3..6 tasks
    check_against_enumeration(rep % 2 ? random_identical(rng, n, 4) : random_general(rng, n, 4));
  }
}

TEST_CASE("a vehicle may stay home and a dedicated task bounds its vehicle", "[bounds][fast]") {
  // Two vehicles; vehicle 1 is very slow, so the optimum leaves it unused. Task 2 is only
  // for vehicle 0.
  const int n = 4;
  VehicleData fast, slow;
  fast.travel.assign(n + 1, std::vector<double>(n + 1, 0.0));
  slow.travel = fast.travel;
  for (int a = 0; a <= n; ++a)
    for (int b = 0; b <= n; ++b)
      if (a != b) {
        fast.travel[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] = 1.0;
        slow.travel[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] = 100.0;
      }
  slow.eligible = {true, true, false, true};
  const RoutingProblem p({fast, slow}, {0.0, 0.0, 3.0, 0.0}, false);
  CHECK(enumerate_optimum(p) == Approx(8.0));
  CHECK(dedicated_tasks_bound(p) == Approx(5.0).margin(1e-6));
  CHECK(dedicated_tasks_bound(p) <= 5.0);
  check_against_enumeration(p);
}

TEST_CASE("eil51 with 2 vehicles: LP, heuristic, separation", "[bounds]") {
  const RoutingProblem p = routing_from_tsplib(read_tsplib(kTsplib + "eil51.tsp"), 2);
  constexpr double published = 222.73;  // proven optimal, rounded to 0.01
  const HeuristicResult h = solve_heuristic(p, {.seed = 1, .iterations = 1500});
  CHECK(h.evaluation.makespan >= published - 0.005);
  CHECK(h.evaluation.makespan <= published * 1.02);
  const LpBoundResult with = lp_bound(p, h.evaluation.makespan);
  LpBoundOptions no_cuts;
  no_cuts.separate = false;
  const LpBoundResult without = lp_bound(p, h.evaluation.makespan, no_cuts);
  CHECK(with.status == SolveStatus::Optimal);
  CHECK(with.cuts > 0);
  CHECK(with.bound <= published + 0.005);
  CHECK(with.bound >= 0.95 * published);
  // Without subtour elimination the LP is much weaker: separation does real work.
  CHECK(without.cuts == 0);
  CHECK(without.bound < 0.9 * with.bound);
  CHECK(round_trip_bound(p) < with.bound);
}

TEST_CASE("eil51: branch and cut bound stays below the published optimum", "[bounds]") {
  const RoutingProblem p = routing_from_tsplib(read_tsplib(kTsplib + "eil51.tsp"), 2);
  BoundOptions o;
  o.time_limit = 25;
  o.heuristic_iterations = 10000;  // one run, about 1 s: branch and cut gets the rest
  o.heuristic_runs = 1;
  const BoundReport r = compute_bounds(p, o);
  CHECK(r.lower_bound <= 222.73 + 0.005);
  CHECK(r.upper_bound >= 222.73 - 0.005);
  CHECK(r.lower_bound <= r.upper_bound);
  CHECK(evaluate(p, r.tours).makespan == r.upper_bound);
  CHECK(r.lower_bound >= 0.97 * r.upper_bound);
}

TEST_CASE("mTSPLib: no bound above a best-known value", "[bounds]") {
  // Best-known min-max values (exact Euclidean, depot node 1): a lower bound above one would
  // be a false proof. Where the value is a proven optimum (eil51, berlin52 and eil76 with 2
  // vehicles in the literature; eil51 and berlin52 with 3 by duet's branch and cut; berlin52
  // with 5, attained by the round trip bound), no feasible value may lie below it either.
  struct Row {
    const char* file;
    int m;
    double best;
    bool proven;
  };
  const Row rows[] = {{"eil51", 2, 222.73, true},     {"eil51", 3, 159.57, true},
                      {"eil51", 5, 118.13, false},    {"berlin52", 2, 4110.21, true},
                      {"berlin52", 3, 3069.59, true}, {"berlin52", 5, 2440.92, true},
                      {"eil76", 2, 280.85, true},     {"eil76", 3, 195.72, false},
                      {"eil76", 5, 142.88, false},    {"rat99", 2, 665.99, false},
                      {"rat99", 3, 517.72, false},    {"rat99", 5, 450.27, false}};
  for (const Row& row : rows) {
    INFO(row.file << " m=" << row.m);
    const RoutingProblem p = routing_from_tsplib(read_tsplib(kTsplib + row.file + ".tsp"), row.m);
    BoundOptions o;
    o.time_limit = 1.5;
    o.heuristic_iterations = 300;
    o.heuristic_runs = 1;
    const BoundReport r = compute_bounds(p, o);
    for (const NamedBound& b : r.lower_bounds) {
      INFO(b.method);
      CHECK(b.value <= row.best + 0.005);
    }
    CHECK(evaluate(p, r.tours).makespan == r.upper_bound);
    if (row.proven) CHECK(r.upper_bound >= row.best - 0.005);
  }
}

TEST_CASE("bound: the heuristic's tours do not depend on the number of threads", "[bounds]") {
  Rng rng(77);
  const RoutingProblem p = random_general(rng, 14, 3);
  BoundOptions o;
  o.time_limit = 1e6;  // the iteration counts end the runs, not the clock
  o.heuristic_iterations = 200;
  o.heuristic_runs = 4;
  o.branch_and_cut = false;
  const BoundReport one = compute_bounds(p, o);
  o.threads = 3;
  const BoundReport three = compute_bounds(p, o);
  CHECK(one.upper_bound == three.upper_bound);
  CHECK(one.tours.tours == three.tours.tours);
}

TEST_CASE("bound: time limits honoured on a 1 000-task cell's relaxation", "[bounds]") {
  const RoutingProblem p = relaxation_of(random_cell(1000, 1, 0.3));
  for (const double limit : {0.5, 3.0}) {
    INFO("limit " << limit);
    BoundOptions o;
    o.time_limit = limit;
    o.threads = 2;
    const auto start = std::chrono::steady_clock::now();
    const BoundReport r = compute_bounds(p, o);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    CHECK(wall <= limit + 0.5);
    CHECK(r.status == SolveStatus::TimeLimit);
    CHECK(evaluate(p, r.tours).makespan == r.upper_bound);  // a valid plan, however early
    CHECK(r.lower_bound > 0.0);
    CHECK(r.lower_bound <= r.upper_bound);
  }
}

TEST_CASE("heuristic is deterministic per seed", "[bounds]") {
  Rng rng(5);
  const RoutingProblem p = random_general(rng, 12, 3);
  const auto a = solve_heuristic(p, {.seed = 3, .iterations = 300});
  const auto b = solve_heuristic(p, {.seed = 3, .iterations = 300});
  CHECK(a.solution.tours == b.solution.tours);
  CHECK(a.evaluation.makespan == b.evaluation.makespan);
  CHECK(a.iterations == 300);
}

TEST_CASE("heuristic elite: distinct valid tours, best first, the returned tours unchanged",
          "[bounds]") {
  Rng rng(9);
  const RoutingProblem p = random_general(rng, 14, 2);
  const auto plain = solve_heuristic(p, {.seed = 4, .iterations = 400});
  const auto kept = solve_heuristic(p, {.seed = 4, .iterations = 400, .elite = 8});
  CHECK(plain.elite.empty());
  CHECK(kept.solution.tours == plain.solution.tours);  // keeping an elite changes no draw
  REQUIRE(kept.elite.size() >= 2);
  REQUIRE(kept.elite.size() <= 8);
  CHECK(kept.elite.front().tours == kept.solution.tours);
  double previous = 0.0;
  for (std::size_t i = 0; i < kept.elite.size(); ++i) {
    const double ms = evaluate(p, kept.elite[i]).makespan;  // throws for an invalid solution
    CHECK(ms >= previous * (1 - 1e-9) - 1e-9);  // improves() ties within a relative 1e-9
    previous = ms;
    for (std::size_t j = 0; j < i; ++j) CHECK(kept.elite[j].tours != kept.elite[i].tours);
  }
}

TEST_CASE("evaluate and the problem reject invalid input", "[bounds][fast]") {
  VehicleData v;
  v.travel = {{0, 1, 2}, {1, 0, 3}, {2, 3, 0}};
  const RoutingProblem p({v, v}, {1.0, 0.0}, true);
  CHECK(evaluate(p, {{{0, 1}, {}}}).makespan == Approx(2 + 3 + 1 + 1));
  CHECK(evaluate(p, {{{1}, {0}}}).makespan == Approx(4.0));
  CHECK_THROWS_WITH(evaluate(p, {{{0}, {}}}), Catch::Contains("task 1 not served"));
  CHECK_THROWS_WITH(evaluate(p, {{{0, 1}, {1}}}), Catch::Contains("served twice"));
  CHECK_THROWS_WITH(evaluate(p, {{{0, 1}}}), Catch::Contains("1 tours for 2 vehicles"));
  VehicleData asym = v;
  asym.travel[0][1] = 5;
  CHECK_THROWS_WITH(RoutingProblem({asym}, {0, 0}, false), Catch::Contains("not symmetric"));
  CHECK_THROWS_WITH(RoutingProblem({v, asym}, {0, 0}, true), Catch::Contains("not symmetric"));
  VehicleData other = v;
  other.travel[1][2] = other.travel[2][1] = 4;
  CHECK_THROWS_WITH(RoutingProblem({v, other}, {0, 0}, true), Catch::Contains("identical"));
  VehicleData none = v;
  none.eligible = {true, false};
  CHECK_THROWS_WITH(RoutingProblem({none}, {0, 0}, false),
                    Catch::Contains("task 1 has no eligible"));
  CHECK_THROWS_WITH(RoutingProblem({v}, {0, 0, 0}, false), Catch::Contains("expected 4"));
  CHECK_THROWS_WITH(RoutingProblem({v}, {-1, 0}, false), Catch::Contains("negative"));
  const RoutingProblem q({v, none}, {0, 0}, false);
  CHECK_THROWS_WITH(evaluate(q, {{{}, {1, 0}}}), Catch::Contains("ineligible"));
}

TEST_CASE("TSPLIB reader: shipped files", "[bounds][fast]") {
  const TsplibInstance eil = read_tsplib(kTsplib + "eil51.tsp");
  CHECK(eil.name == "eil51");
  REQUIRE(eil.x.size() == 51);
  CHECK(eil.x[0] == 37);
  CHECK(eil.y[0] == 52);
  const TsplibInstance berlin = read_tsplib(kTsplib + "berlin52.tsp");
  CHECK(berlin.name == "berlin52");
  REQUIRE(berlin.x.size() == 52);
  CHECK(berlin.x[51] == 1740);
  const RoutingProblem p = routing_from_tsplib(berlin, 3);
  CHECK(p.num_tasks() == 51);
  CHECK(p.num_vehicles() == 3);
  CHECK(p.identical());
  CHECK(p.travel(0, 0, 1) == Approx(std::hypot(565.0 - 25.0, 575.0 - 185.0)));  // not rounded
}

TEST_CASE("TSPLIB reader: malformed input", "[bounds][fast]") {
  const std::string head = "NAME: t\nTYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\n";
  CHECK_NOTHROW(parse_tsplib(head + "NODE_COORD_SECTION\n1 0 0\n2 1 0\n3 0 1\nEOF\n", "t"));
  CHECK_THROWS_WITH(parse_tsplib(head + "EOF\n", "t"),
                    Catch::Contains("missing NODE_COORD_SECTION"));
  CHECK_THROWS_WITH(parse_tsplib("NAME: t\nDIMENSION: three\n", "t"),
                    Catch::Contains("bad DIMENSION"));
  CHECK_THROWS_WITH(parse_tsplib("NAME: t\nDIMENSION: 0\n", "t"), Catch::Contains("bad DIMENSION"));
  CHECK_THROWS_WITH(
      parse_tsplib("NAME: t\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n", "t"),
      Catch::Contains("before DIMENSION"));
  CHECK_THROWS_WITH(parse_tsplib("NAME: t\nEDGE_WEIGHT_TYPE: EUC_2D\n", "t"),
                    Catch::Contains("missing DIMENSION"));
  CHECK_THROWS_WITH(parse_tsplib(head + "NODE_COORD_SECTION\n1 0 0\n2 1 0\n", "t"),
                    Catch::Contains("truncated NODE_COORD_SECTION: 2 of 3"));
  CHECK_THROWS_WITH(parse_tsplib(head + "NODE_COORD_SECTION\n1 0 0\n2 1\n3 0 1\n", "t"),
                    Catch::Contains("t:7: malformed node line"));
  CHECK_THROWS_WITH(parse_tsplib(head + "NODE_COORD_SECTION\n1 0 0\n1 1 0\n3 0 1\n", "t"),
                    Catch::Contains("listed twice"));
  CHECK_THROWS_WITH(parse_tsplib(head + "NODE_COORD_SECTION\n1 0 0\n7 1 0\n3 0 1\n", "t"),
                    Catch::Contains("outside 1..3"));
  CHECK_THROWS_WITH(parse_tsplib("NAME: t\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: GEO\n", "t"),
                    Catch::Contains("unsupported EDGE_WEIGHT_TYPE"));
  CHECK_THROWS_WITH(read_tsplib(kTsplib + "no_such_file.tsp"), Catch::Contains("cannot read"));
}

TEST_CASE("TSPLIB reader: control bytes, invalid UTF-8 and magnitudes", "[bounds]") {
  const std::string rest =
      "DIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 1 0\n3 0 1\nEOF\n";
  auto error = [](const std::string& text) -> std::string {
    try {
      (void)parse_tsplib(text, "t");
    } catch (const TsplibError& e) {
      return e.what();
    }
    return "";
  };
  // Issue 11: \r, \x0b and \x1c inside a line reached the terminal raw.
  CHECK(error("NAME: a\rb\n" + rest) ==
        "t:1: control byte \\x0d in the line (only tabs and line ends are allowed)");
  CHECK(error("NAME: a\x0b"
              "b\n" +
              rest)
            .rfind("t:1: control byte \\x0b", 0) == 0);
  CHECK(error("NAME: t\n" + rest.substr(0, rest.find("2 1 0")) + "2 1\x1c 0\n3 0 1\n")
            .rfind("t:6: control byte \\x1c", 0) == 0);
  // CRLF files and tabs are fine.
  std::string crlf = "NAME:\tt\n" + rest;
  for (std::size_t k = 0; (k = crlf.find('\n', k)) != std::string::npos; k += 2)
    crlf.replace(k, 1, "\r\n");
  CHECK(error(crlf).empty());
  // Issue 11: a non-UTF-8 NAME made `bound --tsplib FILE --json` throw type_error.316.
  CHECK(parse_tsplib("NAME: caf\xe9\n" + rest, "t").name == "caf\\xe9");
  CHECK(parse_tsplib("NAME: caf\xc3\xa9\n" + rest, "t").name == "caf\xc3\xa9");
  // Quoted input is escaped and cut.
  const std::string junk = error("NAME: t\n" + std::string(100000, '\xff') + "\n");
  CHECK(junk.size() < 200);
  CHECK(junk.rfind("t:2: unexpected line '\\xff\\xff", 0) == 0);
  // DIMENSION and coordinates within the documented limits.
  CHECK(error("NAME: t\nDIMENSION: 10002\n") ==
        "t:2: DIMENSION 10002 above the limit of 10001 nodes");
  CHECK(error("NAME: t\nDIMENSION: 99999999999999999999999\n").find("bad DIMENSION") !=
        std::string::npos);
  CHECK(error("NAME: t\n" + rest.substr(0, rest.find("2 1 0")) + "2 1e10 0\n3 0 1\n") ==
        "t:6: coordinate out of range (|x|, |y| <= 1e9)");
  CHECK(error("NAME: t\n" + rest.substr(0, rest.find("2 1 0")) + "2 1e999 0\n3 0 1\n")
            .find("malformed node line") != std::string::npos);
}
