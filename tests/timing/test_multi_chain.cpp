// K-chain timing (model/multi_chain.hpp, solvers/timing/multi_chain.hpp): the exact branch and
// bound against independent brute-force references and the CBC MILP, the priority timing's
// feasibility and gap, hand-made cases with known answers, JSON, and the speed on cell-like
// problems.
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <string>

#include "bench/random_problems.hpp"
#include "core/limits.hpp"
#include "core/rng.hpp"
#include "solvers/timing/coordination.hpp"
#include "solvers/timing/milp.hpp"
#include "solvers/timing/multi_chain.hpp"
#include "tests/support.hpp"
#include "tests/timing/brute_force.hpp"
#include "tests/timing/multi_chain_brute_force.hpp"

using namespace duet;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A count from the environment (to run many more cases by hand), or `fallback`.
int env_count(const char* name, int fallback) {
  const char* v = std::getenv(name);
  if (!v || !*v) return fallback;
  const long n = std::strtol(v, nullptr, 10);
  return n > 0 ? static_cast<int>(n) : fallback;
}

bool close(double x, double y, double rel) {
  return std::abs(x - y) <= rel * std::max(1.0, std::abs(y));
}

std::string describe(const MultiChainProblem& p) {
  return p.to_json().dump();
}

std::string ok(const std::optional<std::string>& err) {
  return err ? *err : "ok";
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

const double kDensities[] = {0.0, 0.02, 0.05, 0.1, 0.15, 0.25, 0.4, 0.6};

bench::RandomMultiChainSpec random_spec(Rng& rng, int chains, int max_ops) {
  bench::RandomMultiChainSpec spec;
  spec.chains = chains;
  spec.min_ops = 1;
  spec.max_ops = max_ops;
  spec.density = kDensities[rng.index(8)];
  spec.pair_share = rng.chance(0.3) ? rng.uniform(0.3, 1.0) : 1.0;
  spec.zero_share = rng.chance(0.4) ? 0.0 : rng.uniform(0.1, 0.5);
  spec.dyadic = rng.chance(0.5);  // equal durations and exact ties
  spec.end_conflicts = rng.chance(0.3);
  return spec;
}

MultiChainProblem make(std::vector<std::vector<double>> chains,
                       std::vector<ChainConflicts> conflicts) {
  return MultiChainProblem(std::move(chains), std::move(conflicts));
}

// Exact, both references and the priority timing on a hand-made problem; the exact makespan
// (+inf when infeasible).
double solve_all(const MultiChainProblem& p) {
  INFO(describe(p));
  const auto exact = solve_multi_chain_exact(p);
  const auto all = enumerate_multi_chain(p, 16);
  const auto bf = brute_force_multi_chain(p);
  const auto milp = solve_multi_chain_milp(p);
  REQUIRE(bf.status == exact.status);
  REQUIRE(milp.status == exact.status);
  if (all.status != SolveStatus::IterationLimit) REQUIRE(all.status == exact.status);
  const auto prio = solve_multi_chain_priority(p);
  if (exact.status == SolveStatus::Infeasible) {
    REQUIRE(!prio.has_schedule());
    return kInf;
  }
  REQUIRE(exact.status == SolveStatus::Optimal);
  INFO(ok(check_schedule(p, exact)));
  REQUIRE(!check_schedule(p, exact));
  REQUIRE(close(bf.makespan, exact.makespan, 1e-9));
  REQUIRE(close(milp.makespan, exact.makespan, 1e-6));
  if (prio.has_schedule()) REQUIRE(prio.makespan >= exact.makespan - 1e-9);
  return exact.makespan;
}

}  // namespace

TEST_CASE("multi-chain: exact agrees with the brute force on random problems",
          "[timing][multichain][fast]") {
  const int cases = env_count("DUET_MULTICHAIN_CASES", 3000);
  MultiChainSolver solver;
  Rng rng(20240615);
  int feasible = 0, infeasible = 0, skipped = 0, enumerated = 0;
  int prio_optimal = 0, prio_worse = 0, prio_failed = 0, first_is_optimal = 0;
  double gap_sum = 0.0, gap_max = 0.0, exact_s = 0.0, ref_s = 0.0;
  std::uint64_t nodes = 0, nodes_max = 0;
  for (int trial = 0; trial < cases; ++trial) {
    const int chains = 3 + trial % 2;
    const auto p = bench::random_multi_chain_problem(rng, random_spec(rng, chains, 6));
    std::size_t conflicts = 0;
    for (const auto& pr : p.pairs()) conflicts += pr.problem.conflicts().size();
    auto t0 = std::chrono::steady_clock::now();
    const auto ref =
        conflicts <= 12 ? enumerate_multi_chain(p, 12) : brute_force_multi_chain(p, 100000);
    ref_s += seconds_since(t0);
    if (ref.status == SolveStatus::IterationLimit) {
      ++skipped;
      continue;
    }
    if (conflicts <= 12) ++enumerated;
    INFO(describe(p));
    t0 = std::chrono::steady_clock::now();
    const auto got = solver.solve(p);
    exact_s += seconds_since(t0);
    nodes += solver.stats().nodes;
    nodes_max = std::max(nodes_max, solver.stats().nodes);
    REQUIRE(got.status == ref.status);
    const auto prio = solve_multi_chain_priority(p);
    if (ref.status == SolveStatus::Infeasible) {
      ++infeasible;
      REQUIRE(prio.status == SolveStatus::Infeasible);
      continue;
    }
    ++feasible;
    INFO("exact " << got.makespan << ", reference " << ref.makespan);
    REQUIRE(close(got.makespan, ref.makespan, 1e-9));
    INFO(ok(check_schedule(p, got)));
    REQUIRE(!check_schedule(p, got));
    REQUIRE(!check_schedule(p, ref));
    if (solver.stats().first_makespan <= got.makespan + 1e-9) ++first_is_optimal;
    if (!prio.has_schedule()) {
      ++prio_failed;
      continue;
    }
    INFO(ok(check_schedule(p, prio)));
    REQUIRE(!check_schedule(p, prio));
    REQUIRE(prio.makespan >= got.makespan - 1e-9 * std::max(1.0, got.makespan));
    if (prio.status == SolveStatus::Optimal) REQUIRE(close(prio.makespan, got.makespan, 1e-9));
    const double gap = (prio.makespan - got.makespan) / std::max(1e-9, got.makespan);
    if (gap > 1e-9) ++prio_worse;
    if (prio.status == SolveStatus::Optimal) ++prio_optimal;
    gap_sum += std::max(0.0, gap);
    gap_max = std::max(gap_max, gap);
  }
  WARN("multichain random: " << cases << " cases, " << feasible << " feasible, " << infeasible
                             << " infeasible, " << skipped << " skipped (" << enumerated
                             << " by enumeration); exact " << exact_s << " s (" << nodes
                             << " nodes, max " << nodes_max << "), references " << ref_s
                             << " s; priority: " << prio_failed << " failed, " << prio_worse
                             << " worse, " << prio_optimal << " proven optimal, mean gap "
                             << 100.0 * gap_sum / std::max(1, feasible - prio_failed)
                             << " %, max gap " << 100.0 * gap_max << " %; the first incumbent was "
                             << "optimal in " << first_is_optimal);
  CHECK(feasible + infeasible >= cases * 9 / 10);
  CHECK(infeasible >= cases / 20);
  CHECK(feasible >= cases / 4);
}

TEST_CASE("multi-chain: exact agrees with the brute force on larger sparse problems",
          "[timing][multichain][fast]") {
  // Up to 5 chains (the priority timing's heuristic orders beyond K = 4), up to 9 operations,
  // empty chains, sparse conflicts: deeper searches than above.
  const int cases = env_count("DUET_MULTICHAIN_CASES", 3000) / 5;
  MultiChainSolver solver;
  Rng rng(4711);
  int compared = 0, infeasible = 0, skipped = 0;
  std::uint64_t nodes = 0;
  for (int trial = 0; trial < cases; ++trial) {
    auto spec = random_spec(rng, 3 + trial % 3, 9);
    spec.min_ops = trial % 7 == 0 ? 0 : 2;
    spec.density = rng.uniform(0.01, 0.2);
    const auto p = bench::random_multi_chain_problem(rng, spec);
    const auto ref = brute_force_multi_chain(p, 50000);
    if (ref.status == SolveStatus::IterationLimit) {
      ++skipped;
      continue;
    }
    INFO(describe(p));
    const auto got = solver.solve(p);
    nodes += solver.stats().nodes;
    REQUIRE(got.status == ref.status);
    const auto prio = solve_multi_chain_priority(p);
    if (ref.status == SolveStatus::Infeasible) {
      ++infeasible;
      REQUIRE(!prio.has_schedule());
      continue;
    }
    REQUIRE(close(got.makespan, ref.makespan, 1e-9));
    REQUIRE(!check_schedule(p, got));
    if (prio.has_schedule()) {
      REQUIRE(!check_schedule(p, prio));
      REQUIRE(prio.makespan >= got.makespan - 1e-9 * std::max(1.0, got.makespan));
    }
    ++compared;
  }
  WARN("multichain larger: " << cases << " cases, " << compared << " feasible, " << infeasible
                             << " infeasible, " << skipped << " skipped; " << nodes << " nodes");
  CHECK(compared + infeasible >= cases * 8 / 10);
  CHECK(compared >= cases / 2);
}

TEST_CASE("multi-chain: the priority timing's orders", "[timing][multichain][fast]") {
  Rng rng(2718);
  for (int trial = 0; trial < 300; ++trial) {
    const int K = 3 + trial % 4;
    const auto p = bench::random_multi_chain_problem(rng, random_spec(rng, K, 5));
    INFO(describe(p));
    std::vector<int> id(static_cast<std::size_t>(K));
    for (int k = 0; k < K; ++k) id[static_cast<std::size_t>(k)] = k;
    PriorityOptions one;
    one.max_orders = 1;  // the identity order, both rebuilds of the start times
    const auto first = solve_multi_chain_priority(p, one);
    const auto identity = solve_multi_chain_order(p, id);
    if (identity.has_schedule()) {
      REQUIRE(first.has_schedule());
      REQUIRE(first.makespan <= identity.makespan + 1e-12);
      REQUIRE(!check_schedule(p, identity));
    }
    const auto all = solve_multi_chain_priority(p);
    PriorityOptions many;
    many.max_orders = 40;
    const auto more = solve_multi_chain_priority(p, many);
    if (first.has_schedule()) {
      REQUIRE(all.has_schedule());
      REQUIRE(all.makespan <= first.makespan + 1e-12);
    }
    if (all.has_schedule()) {
      REQUIRE(more.has_schedule());
      REQUIRE(more.makespan <= all.makespan + 1e-12);
      REQUIRE(!check_schedule(p, more));
    }
  }
  CHECK_THROWS_AS(solve_multi_chain_order(MultiChainProblem(), {0, 0}), std::invalid_argument);
}

TEST_CASE("multi-chain: the branching reference agrees with full enumeration",
          "[timing][multichain][fast]") {
  Rng rng(5150);
  int compared = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const auto p = bench::random_multi_chain_problem(rng, random_spec(rng, 3 + trial % 2, 3));
    const auto all = enumerate_multi_chain(p, 11);
    if (all.status == SolveStatus::IterationLimit) continue;
    const auto bf = brute_force_multi_chain(p);
    INFO(describe(p));
    REQUIRE(bf.status == all.status);
    if (all.status == SolveStatus::Optimal) REQUIRE(close(bf.makespan, all.makespan, 1e-12));
    ++compared;
  }
  CHECK(compared > 150);
}

TEST_CASE("multi-chain: two chains match the coordination diagram and the two-chain references",
          "[timing][multichain][fast]") {
  const int cases = env_count("DUET_MULTICHAIN_CASES", 3000) / 3;
  MultiChainSolver solver;
  CoordinationSolver coordination;
  Rng rng(808);
  int optimal = 0, infeasible = 0;
  for (int trial = 0; trial < cases; ++trial) {
    bench::RandomTimingSpec spec;
    spec.n = rng.index(7);  // empty chains too
    spec.m = 1 + rng.index(6);
    spec.density = kDensities[rng.index(8)];
    spec.zero_share = rng.uniform(0.0, 0.5);
    spec.dyadic = rng.chance(0.5);
    spec.end_conflicts = rng.chance(0.3);
    const auto two = bench::random_timing_problem(rng, spec);
    const auto p = MultiChainProblem::from_pair(two);
    REQUIRE(p.size() == 2);
    const auto got = solver.solve(p);
    const auto ref = coordination.solve(two);
    const auto bf = brute_force(two, 200000);
    INFO(two.to_json().dump());
    REQUIRE(got.status == ref.status);
    if (bf.status != SolveStatus::IterationLimit) REQUIRE(bf.status == ref.status);
    if (ref.status != SolveStatus::Optimal) {
      ++infeasible;
      REQUIRE(!solve_multi_chain_priority(p).has_schedule());
      continue;
    }
    ++optimal;
    REQUIRE(got.makespan == ref.makespan);
    REQUIRE(got.start[0] == ref.start_a);
    REQUIRE(got.start[1] == ref.start_b);
    if (bf.status == SolveStatus::Optimal) REQUIRE(close(got.makespan, bf.makespan, 1e-9));
    REQUIRE(!check_schedule(p, got));
    const auto prio = solve_multi_chain_priority(p);
    if (prio.has_schedule()) {
      REQUIRE(!check_schedule(p, prio));
      REQUIRE(prio.makespan >= got.makespan - 1e-9);
    }
  }
  CHECK(optimal > cases / 4);
  CHECK(infeasible > cases / 50);
}

TEST_CASE("multi-chain: exact agrees with the CBC MILP on small random problems",
          "[timing][multichain][fast]") {
  const int cases = env_count("DUET_MULTICHAIN_MILP_CASES", 60);
  MultiChainSolver solver;
  Rng rng(31337);
  int optimal = 0, infeasible = 0;
  double milp_s = 0.0;
  for (int trial = 0; trial < cases; ++trial) {
    auto spec = random_spec(rng, 3 + trial % 2, 5);
    spec.density = std::min(spec.density, 0.25);
    const auto p = bench::random_multi_chain_problem(rng, spec);
    const auto exact = solver.solve(p);
    TimingMilpOptions o;
    o.stop = Termination::after_seconds(30.0);
    const auto t0 = std::chrono::steady_clock::now();
    const auto milp = solve_multi_chain_milp(p, o);
    milp_s += seconds_since(t0);
    INFO(describe(p));
    REQUIRE(milp.status != SolveStatus::TimeLimit);
    REQUIRE(milp.status == exact.status);
    if (exact.status != SolveStatus::Optimal) {
      ++infeasible;
      continue;
    }
    REQUIRE(close(milp.makespan, exact.makespan, 1e-6));
    INFO(ok(check_schedule(p, milp, 1e-6)));
    REQUIRE(!check_schedule(p, milp, 1e-6));
    ++optimal;
  }
  WARN("multichain MILP: " << cases << " cases, " << optimal << " optimal, " << infeasible
                           << " infeasible, all equal to the exact method; CBC " << milp_s << " s");
  CHECK(optimal >= cases / 3);
}

TEST_CASE("multi-chain: the MILP of two chains is the two-chain MILP",
          "[timing][multichain][fast]") {
  Rng rng(4242);
  for (int trial = 0; trial < 30; ++trial) {
    bench::RandomTimingSpec spec;
    spec.n = 1 + rng.index(5);
    spec.m = 1 + rng.index(5);
    spec.density = kDensities[rng.index(6)];
    const auto two = bench::random_timing_problem(rng, spec);
    const auto a = solve_timed_event_milp(two);
    const auto b = solve_multi_chain_milp(MultiChainProblem::from_pair(two));
    INFO(two.to_json().dump());
    REQUIRE(a.status == b.status);
    if (!a.has_schedule()) continue;
    CHECK(a.makespan == b.makespan);
    CHECK(a.start_a == b.start[0]);
    CHECK(a.start_b == b.start[1]);
  }
}

TEST_CASE("multi-chain: hand-made cases with known answers", "[timing][multichain][fast]") {
  // No conflicts: the longest chain.
  CHECK(solve_all(make({{1, 2}, {4}, {0, 0, 3}}, {})) == Approx(4));
  // A point-point conflict at the end points of chains 0 and 2: both stay forever.
  {
    TimedEventConflicts c;
    c.point_point = {{2, 1}};
    const auto p = make({{1, 1}, {2}, {1}}, {{0, 2, c}});
    CHECK(std::isinf(solve_all(p)));
    CHECK(std::isinf(pairwise_lower_bound(p)));
  }
  // A cyclic wait of three chains: 0 must go before 1, 1 before 2 and 2 before 0 (each pair
  // alone is feasible). In a pair (k, l) "A's op before B's" is op_op (1, 1) with A standing at
  // home during B's op (point_op (0, 1)); "B's before A's" is op_op (1, 1) with op_point (1, 0).
  {
    TimedEventConflicts before, after;
    before.op_op = after.op_op = {{1, 1}};
    before.point_op = {{0, 1}};
    after.op_point = {{1, 0}};
    const auto p = make({{1}, {1}, {1}}, {{0, 1, before}, {1, 2, before}, {0, 2, after}});
    CHECK(pairwise_lower_bound(p) == Approx(2));
    CHECK(std::isinf(solve_all(p)));
    MultiChainStats stats;
    const auto s = solve_multi_chain_exact(p, {}, &stats);
    CHECK(s.status == SolveStatus::Infeasible);
    CHECK(stats.nodes > 0);  // proven by the search: no pair and no order tells
    // Without the third conflict the chains run one after another.
    CHECK(solve_all(make({{1}, {1}, {1}}, {{0, 1, before}, {1, 2, before}})) == Approx(3));
  }
  // Three chains each with one unit op in pairwise op-op conflict: one after another.
  {
    TimedEventConflicts c;
    c.op_op = {{1, 1}};
    CHECK(solve_all(make({{1}, {1}, {1}}, {{0, 1, c}, {0, 2, c}, {1, 2, c}})) == Approx(3));
  }
  // The priority timing is worse than the optimum. Chain 1's op must neither overlap chain 2's
  // first op nor go on while chain 2 stands at its end (op_point (1, 2)), and chain 0's op must
  // not overlap chain 1's. Optimal: chain 2 does op 1 in [0, 2], waits at point 1 and does op 2
  // in [3, 4], while chain 1 runs in [2, 4] and chain 0 in [0, 1]. A chain timed before
  // chain 1 never waits: chain 2 first leaves chain 1 no room; chain 1 first pushes chain 2's op
  // 1 behind it.
  {
    TimedEventConflicts c01, c12;
    c01.op_op = {{1, 1}};
    c12.op_op = {{1, 1}};
    c12.op_point = {{1, 2}};
    const auto p = make({{1}, {2}, {2, 1}}, {{0, 1, c01}, {1, 2, c12}});
    CHECK(solve_all(p) == Approx(4));
    CHECK(pairwise_lower_bound(p) == Approx(4));
    const auto prio = solve_multi_chain_priority(p);
    CHECK(prio.status == SolveStatus::Feasible);
    CHECK(prio.makespan == Approx(5));
    CHECK(solve_multi_chain_order(p, {1, 0, 2}).makespan == Approx(5));
    CHECK(solve_multi_chain_order(p, {0, 1, 2}).makespan == Approx(6));
    for (const std::vector<int>& o : {std::vector<int>{2, 1, 0}, {2, 0, 1}, {0, 2, 1}})
      CHECK(solve_multi_chain_order(p, o).status == SolveStatus::Infeasible);
    MultiChainStats stats;
    const auto exact = solve_multi_chain_exact(p, {}, &stats);
    CHECK(stats.first_makespan == Approx(5));
    CHECK(stats.lower_bound == Approx(4));
    CHECK(exact.makespan == Approx(4));
    CHECK(exact.start[2][1] == Approx(3));
  }
  // Zero-duration operations and empty chains: an instant clashes only strictly inside.
  {
    TimedEventConflicts c;
    c.op_op = {{1, 1}};
    CHECK(solve_all(make({{0}, {2}, {}}, {{0, 1, c}, {1, 2, {}}})) == Approx(2));
    TimedEventConflicts home;
    home.point_op = {{0, 1}};  // an empty chain stands at point 0 forever
    CHECK(solve_all(make({{1}, {2}, {}}, {{1, 2, {}}, {0, 1, {}}, {0, 2, {}}})) == Approx(2));
    CHECK(std::isinf(solve_all(make({{}, {2}, {1}}, {{0, 1, home}}))));
    CHECK(solve_all(make({{}, {0}, {1}}, {{0, 1, home}})) == Approx(1));
  }
}

TEST_CASE("multi-chain: JSON round trip and the two-chain format", "[timing][multichain][fast]") {
  const std::string text = R"({"chains": [[1, 0.5], [2], [0, 3, 1]],
    "conflicts": [{"chains": [1, 2], "op_op": [[1, 2], [1, 1], [1, 2]]},
                  {"chains": [0, 2], "point_point": [[0, 1]], "op_point": []},
                  {"chains": [0, 1]}]})";
  const auto p = parse_multi_chain_problem(text);
  REQUIRE(p.size() == 3);
  CHECK(p.ops(2) == 3);
  CHECK(p.horizon() == Approx(7.5));
  REQUIRE(p.pairs().size() == 2);  // (0, 1) has no conflict: dropped
  CHECK(p.pairs()[0].k == 0);
  CHECK(p.pairs()[0].l == 2);
  CHECK(p.pairs()[1].k == 1);
  CHECK(p.pairs()[1].problem.conflicts().op_op.size() == 2);  // deduplicated
  CHECK(p.pairs()[1].problem.a() == p.chain(1));
  CHECK(p.pairs()[1].problem.b() == p.chain(2));
  CHECK(p.pair(0, 1) == nullptr);
  REQUIRE(p.pair(1, 2) != nullptr);
  CHECK(p.pair(1, 2)->has(ConflictKind::OpOp, 1, 2));
  const auto j = p.to_json();
  CHECK(j.contains("chains"));
  CHECK(MultiChainProblem::from_json(j) == p);
  CHECK(parse_multi_chain_problem(j.dump()).to_json().dump() == j.dump());
  // A two-chain file reads as K = 2 and is written back as it was.
  const std::string two =
      R"({"A": [1, 0.5], "B": [2], "conflicts": {"op_op": [[2, 1]], "point_op": [[0, 1]]}})";
  const auto q = parse_multi_chain_problem(two);
  REQUIRE(q.size() == 2);
  CHECK(q.chain(0) == std::vector<double>{1, 0.5});
  REQUIRE(q.pair(0, 1) != nullptr);
  const auto t = parse_timed_event_problem(two);
  CHECK(q.to_json().dump() == t.to_json().dump());
  CHECK(MultiChainProblem::from_pair(t) == q);
  // Two chains in the K-chain format are written in the two-chain format too.
  const auto r = parse_multi_chain_problem(
      R"({"chains": [[1, 0.5], [2]], "conflicts": [{"chains": [0, 1], "op_op": [[2, 1]],
          "point_op": [[0, 1]]}]})");
  CHECK(r == q);
  CHECK(r.to_json().dump() == t.to_json().dump());
  // Without conflicts.
  const auto e = parse_multi_chain_problem(R"({"A": [], "B": [1]})");
  CHECK(e.to_json().dump() == parse_timed_event_problem(R"({"A": [], "B": [1]})").to_json().dump());
  // Files: read, errors prefixed with the path.
  const std::string dir = duet::test::temp_dir("multichain-json");
  std::ofstream(dir + "/p.json") << j.dump();
  CHECK(read_multi_chain_problem(dir + "/p.json") == p);
  std::ofstream(dir + "/bad.json") << R"({"chains": [[1], [-1]]})";
  try {
    read_multi_chain_problem(dir + "/bad.json");
    FAIL("accepted a negative duration");
  } catch (const TimedEventError& err) {
    CHECK(std::string(err.what()) ==
          dir + "/bad.json: chains[1][0]: duration must be in [0, 1e7] s (got -1)");
  }
  // Schedules.
  MultiChainSchedule s{SolveStatus::Optimal, 3.0, {{0.0}, {1.0, 2.0}}};
  CHECK(to_json(s).dump() == R"({"makespan":3.0,"start":[[0.0],[1.0,2.0]],"status":"optimal"})");
  CHECK(to_json(MultiChainSchedule{}).dump() == R"({"status":"infeasible"})");
}

TEST_CASE("multi-chain: invalid problems name the field", "[timing][multichain][fast]") {
  auto err = [](const std::string& text) -> std::string {
    try {
      parse_multi_chain_problem(text);
    } catch (const TimedEventError& e) {
      return e.what();
    }
    return "";
  };
  const std::string chains = R"("chains": [[1, 2], [1], [3]])";
  auto with = [&](const std::string& conflicts) {
    return err("{" + chains + R"(, "conflicts": [)" + conflicts + "]}");
  };
  CHECK(with(R"({"chains": [0, 1]}, {"chains": [0, 2]}, {"chains": [5, 1]})") ==
        "conflicts[2].chains: chain index 5 out of range 0..2");
  CHECK(with(R"({"chains": [-1, 1]})") == "conflicts[0].chains: chain index -1 out of range 0..2");
  CHECK(with(R"({"chains": [18446744073709551615, 1]})") ==
        "conflicts[0].chains: chain index 18446744073709551615 out of range 0..2");
  CHECK(with(R"({"chains": [1, 1]})") ==
        "conflicts[0].chains: a chain cannot conflict with itself ([1, 1])");
  CHECK(with(R"({"chains": [2, 0]})").rfind("conflicts[0].chains: expected k < l (got [2, 0]", 0) ==
        0);
  CHECK(with(R"({"chains": [0, 1], "op_op": [[1, 1]]}, {"chains": [0, 1]})") ==
        "conflicts[1].chains: pair [0, 1] listed twice (also conflicts[0])");
  CHECK(with(R"({"chains": [0, 2], "op_op": [[3, 1]]})") ==
        "conflicts[0].op_op[0]: operation index 3 of A (chain 0) out of range 1..2");
  CHECK(with(R"({"chains": [1, 2], "point_point": [[0, 2]]})") ==
        "conflicts[0].point_point[0]: point index 2 of B (chain 2) out of range 0..1");
  CHECK(with(R"({"chains": [0, 1], "op_op": [[1]]})") ==
        "conflicts[0].op_op[0]: expected a pair [i, j]");
  CHECK(with(R"({"chains": [0, 1], "opop": []})") ==
        "conflicts[0]: unknown key \"opop\" (expected chains, op_op, point_op, op_point, "
        "point_point)");
  CHECK(with(R"({"op_op": []})") ==
        "conflicts[0].chains: missing (the pair [k, l] of chain indices)");
  CHECK(with(R"({"chains": [0]})") ==
        "conflicts[0].chains: expected a pair [k, l] of integer chain indices");
  CHECK(with(R"({"chains": [0, 1.5]})") ==
        "conflicts[0].chains: expected a pair [k, l] of integer chain indices");
  CHECK(with(R"(3)") == "conflicts[0]: expected an object {\"chains\": [k, l], \"op_op\": ...}");
  CHECK(err("{" + chains + R"(, "conflicts": {}})") ==
        "conflicts: expected an array of {\"chains\": [k, l], \"op_op\": ...} objects");
  CHECK(err(R"({"chains": [[1, -2], [1]]})") ==
        "chains[0][1]: duration must be in [0, 1e7] s (got -2)");
  CHECK(err(R"({"chains": [[1, "NaN"], [1]]})") == "chains[0][1]: expected a number, got string");
  CHECK(err(R"({"chains": [[1], "x"]})") == "chains[1]: expected an array of durations");
  CHECK(err(R"({"chains": [[1]]})") == "chains: expected 2 to 16 chains (got 1)");
  CHECK(err(R"({"chains": 3})") ==
        "chains: expected an array of chains (each an array of durations)");
  CHECK(err("{" + chains + R"(, "extra": 1})") ==
        "problem: unknown key \"extra\" (expected chains, conflicts)");
  CHECK(err(R"({"chains": [[1], [1]], "A": [1]})") ==
        "problem: unknown key \"A\" (expected chains, conflicts)");
  CHECK(err(R"({"conflicts": []})") ==
        "problem: expected the key chains (K chains) or the keys A and B (two chains)");
  CHECK(err(R"({"chains": [[1], [1]], "chains": [[1], [1]]})") ==
        "problem: duplicate key \"chains\" at the top level");
  CHECK(err(R"({"chains": [[1], [1e999]]})") ==
        "problem: chains[1][0]: number 1e999 is out of range (line 1, column 24)");
  CHECK(err(R"({"chains": [[1], [1]], "conflicts": [{"chains": [0, 1)")
            .rfind("problem: malformed JSON", 0) == 0);
  CHECK(err("{\"chains\": " + std::string(100000, '[')).find("nested deeper than 64 levels") !=
        std::string::npos);
  CHECK(err(R"({"A": [1], "B": [-1]})") == "B[0]: duration must be in [0, 1e7] s (got -1)");
  CHECK(err("[]").rfind("problem:", 0) == 0);
  for (const std::string& e :
       {with(R"({"chains": [5, 1]})"), err(R"({"chains": [[1], [1]], "conflicts": [)"),
        err(R"({"chains": [[1, "NaN"], [1]]})"), with(R"({"chains": [0, 1]}, {"chains": [0, 1]})")})
    CHECK(e.find('\n') == std::string::npos);
  // The constructor checks the same, and the limits.
  CHECK_THROWS_AS(make({{1}, {std::nan("")}}, {}), TimedEventError);
  CHECK_THROWS_AS(make({{1}, {kInf}}, {}), TimedEventError);
  CHECK_THROWS_AS(make(std::vector<std::vector<double>>(limits::kMaxChains + 1, {1.0}), {}),
                  TimedEventError);
  CHECK_NOTHROW(make(std::vector<std::vector<double>>(limits::kMaxChains, {1.0}), {}));
  try {
    const std::vector<double> big(5000, 1.0);
    make({{1}, big, big}, {});
    FAIL("accepted chains beyond the size limit");
  } catch (const TimedEventError& e) {
    CHECK(std::string(e.what()).rfind("chains: chains 1 and 2 have 5000 x 5000 operations", 0) ==
          0);
  }
}

TEST_CASE("multi-chain: check_schedule reports the first violation", "[timing][multichain][fast]") {
  TimedEventConflicts c;
  c.op_op = {{1, 1}};
  const auto p = make({{2}, {1}, {3}}, {{0, 2, c}});
  MultiChainSchedule s{SolveStatus::Optimal, 5.0, {{0.0}, {0.0}, {2.0}}};
  CHECK(!check_schedule(p, s));
  s.start[2] = {1.5};
  s.makespan = 4.5;
  const auto e = check_schedule(p, s);
  REQUIRE(e);
  CHECK(*e ==
        "chains (0, 2): op_op (1, 1): neither e0_1 = 2 <= s2_1 = 1.5 nor e2_1 = 4.5 <= "
        "s0_1 = 0");
  s = {SolveStatus::Optimal, 5.0, {{0.0}, {0.0}, {2.0}}};
  s.makespan = 4.0;
  CHECK(check_schedule(p, s)->rfind("makespan 4 differs", 0) == 0);
  s.makespan = 5.0;
  s.start[1] = {-1.0};
  CHECK(*check_schedule(p, s) == "s1_1 = -1 < 0");
  s.start[1] = {};
  CHECK(check_schedule(p, s)->rfind("chain 1: schedule has 0 start times", 0) == 0);
  s.start.pop_back();
  CHECK(check_schedule(p, s)->rfind("schedule has 2 chains", 0) == 0);
  const auto q = make({{1, 1}, {1}}, {});
  MultiChainSchedule t{SolveStatus::Optimal, 2.0, {{0.5, 1.0}, {0.0}}};
  CHECK(*check_schedule(q, t) == "chain 0: s0_2 = 1 < e0_1 = 1.5");
}

TEST_CASE("multi-chain: limits and stop conditions", "[timing][multichain][fast]") {
  // A problem the priority timing cannot solve optimally, so that the search has work to do.
  Rng rng(77);
  MultiChainProblem hard;
  MultiChainStats stats;
  for (int trial = 0; trial < 1000; ++trial) {
    bench::RandomMultiChainSpec spec;
    spec.chains = 3;
    spec.min_ops = 4;
    spec.max_ops = 6;
    spec.density = 0.1;
    auto p = bench::random_multi_chain_problem(rng, spec);
    const auto s = solve_multi_chain_exact(p, {}, &stats);
    if (s.status == SolveStatus::Optimal && stats.nodes > 20) {
      hard = std::move(p);
      break;
    }
  }
  REQUIRE(hard.size() == 3);
  INFO(describe(hard));
  const auto full = solve_multi_chain_exact(hard, {}, &stats);
  CHECK(stats.lower_bound <= full.makespan + 1e-9);
  CHECK(stats.first_makespan >= full.makespan - 1e-9);
  const auto cut = solve_multi_chain_exact(hard, Termination::after_iterations(3), &stats);
  CHECK(cut.status == SolveStatus::IterationLimit);
  CHECK(stats.nodes <= 4);
  if (cut.has_schedule()) {
    CHECK(!check_schedule(hard, cut));
    CHECK(cut.makespan >= full.makespan - 1e-9);
  }
  const auto stopped =
      solve_multi_chain_exact(hard, Termination([] { return StopReason::Interrupted; }));
  CHECK(stopped.status == SolveStatus::Interrupted);
  CHECK(solve_multi_chain_exact(hard, Termination::after_seconds(0.0)).status ==
        SolveStatus::TimeLimit);
  // Conditions combine: the smaller iteration limit holds, and an interrupt beats it.
  CHECK(solve_multi_chain_exact(
            hard, Termination::after_iterations(3) || Termination::after_iterations(1000000))
            .status == SolveStatus::IterationLimit);
  CHECK(solve_multi_chain_exact(hard, Termination::after_iterations(3) ||
                                          Termination([] { return StopReason::Interrupted; }))
            .status == SolveStatus::Interrupted);
  // The MILP refuses horizons beyond its precision, like the two-chain one.
  TimedEventConflicts c;
  c.op_op = {{1, 1}};
  const auto big = make({{2e6}, {1}, {1}}, {{0, 1, c}, {1, 2, c}});
  CHECK(milp_precision_problem(big).has_value());
  CHECK_THROWS_AS(solve_multi_chain_milp(big), UsageError);
  CHECK(solve_multi_chain_exact(big).makespan == Approx(2e6 + 1));
}

TEST_CASE("multi-chain: speed on cell-like problems of three chains of 50 operations",
          "[timing][multichain]") {
  // Three arms in a row, 50 operations each (moves and zero-duration work), conflicts in the
  // stretches where neighbouring arms reach into the shared middle. Measured on a 2-core
  // machine (Release): about 1 ms a solve at threshold 1.5 (a few hundred to 2 500 conflicts),
  // 5 ms at 1.3 (2 000 to 4 500), at most 16 ms. The bounds below are 10x and more.
  MultiChainSolver solver;
  for (const double threshold : {1.5, 1.3}) {
    Rng rng(1);
    const int count = 20;
    double total_s = 0.0, max_s = 0.0, gap = 0.0;
    std::size_t conflicts = 0;
    std::uint64_t nodes = 0;
    int milp_checked = 0;
    for (int t = 0; t < count; ++t) {
      const auto p = bench::random_cell_like_multi_chain(rng, 3, 50, threshold);
      std::size_t c = 0;
      for (const auto& pr : p.pairs()) c += pr.problem.conflicts().size();
      conflicts += c;
      INFO(describe(p));
      const auto t0 = std::chrono::steady_clock::now();
      const auto s = solver.solve(p, Termination::after_seconds(10.0));
      const double dt = seconds_since(t0);
      total_s += dt;
      max_s = std::max(max_s, dt);
      nodes += solver.stats().nodes;
      REQUIRE(s.status == SolveStatus::Optimal);
      INFO(ok(check_schedule(p, s)));
      REQUIRE(!check_schedule(p, s));
      REQUIRE(s.makespan >= solver.stats().lower_bound - 1e-9);
      REQUIRE(s.makespan <= solver.stats().first_makespan + 1e-9);
      gap += solver.stats().first_makespan / s.makespan - 1.0;
      // CBC agrees where it is fast (a few hundred conflicts: a second or so).
      if (c >= 100 && c <= 400 && milp_checked < 2) {
        TimingMilpOptions mo;
        mo.stop = Termination::after_seconds(60.0);
        const auto m = solve_multi_chain_milp(p, mo);
        if (m.status != SolveStatus::TimeLimit) {
          REQUIRE(m.status == SolveStatus::Optimal);
          REQUIRE(close(m.makespan, s.makespan, 1e-6));
          ++milp_checked;
        }
      }
    }
    WARN("multichain 3 x 50 ops, threshold "
         << threshold << ": " << conflicts / count << " conflicts a problem, "
         << 1e3 * total_s / count << " ms a solve (max " << 1e3 * max_s << " ms), " << nodes / count
         << " nodes a solve; priority gap " << 100.0 * gap / count << " %; " << milp_checked
         << " checked against CBC");
    CHECK(total_s / count < 0.1);
    CHECK(max_s < 2.0);
  }
}
