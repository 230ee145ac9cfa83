// Random cross-checks of the exact coordination-diagram solver against the brute-force
// references and the CBC MILP.
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

#include "bench/random_problems.hpp"
#include "core/rng.hpp"
#include "solvers/timing/coordination.hpp"
#include "solvers/timing/milp.hpp"
#include "tests/timing/brute_force.hpp"

using namespace duet;

namespace {

bool close(double x, double y, double rel) {
  return std::abs(x - y) <= rel * std::max(1.0, std::abs(y));
}

std::string describe(const TimedEventProblem& p) {
  return p.to_json().dump();
}

const double kDensities[] = {0.0, 0.02, 0.05, 0.1, 0.2, 0.35, 0.5, 0.75, 1.0};

}  // namespace

TEST_CASE("exact solver agrees with the brute-force search on random problems", "[timing][fast]") {
  CoordinationSolver solver;
  Rng rng(20240601);
  int compared = 0, skipped = 0, infeasible = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    bench::RandomTimingSpec spec;
    spec.n = 1 + rng.index(trial < 8000 ? 6 : 12);
    spec.m = 1 + rng.index(trial < 8000 ? 6 : 12);
    spec.density = kDensities[rng.index(9)];
    // Dense problems of the larger sizes are nearly all infeasible; keep them sparse enough
    // that the brute force stays fast while every density is still drawn for small sizes.
    if (spec.n * spec.m > 40) spec.density = std::min(spec.density, 0.3);
    spec.zero_share = rng.chance(0.5) ? 0.0 : rng.uniform(0.1, 0.6);
    spec.dyadic = rng.chance(0.5);
    spec.end_conflicts = rng.chance(0.3);
    const auto p = bench::random_timing_problem(rng, spec);
    const auto ref = brute_force(p, 200000);
    if (ref.status == SolveStatus::IterationLimit) {
      ++skipped;
      continue;
    }
    const auto got = solver.solve(p);
    INFO(describe(p));
    REQUIRE(got.status == ref.status);
    if (ref.status == SolveStatus::Infeasible) {
      ++infeasible;
      REQUIRE(std::isinf(solver.makespan(p)));
      continue;
    }
    REQUIRE(close(got.makespan, ref.makespan, 1e-9));
    REQUIRE(solver.makespan(p) == got.makespan);
    const auto err = check_schedule(p, got, 1e-9);
    INFO((err ? *err : std::string("ok")));
    REQUIRE(!err);
    REQUIRE(!check_schedule(p, ref, 1e-9));
    ++compared;
  }
  WARN("feasible " << compared << ", infeasible " << infeasible << ", skipped " << skipped);
  CHECK(compared + infeasible > 19000);
  CHECK(infeasible > 200);
  CHECK(compared > 9000);
}

namespace {

// A small random problem: 1..max_size events per chain, a density among the first
// `densities`, a zero-duration share in [0, max_zero], dyadic durations with chance `dyadic`.
TimedEventProblem small_problem(Rng& rng, int max_size, int densities, double max_zero,
                                double dyadic) {
  bench::RandomTimingSpec spec;
  spec.n = 1 + rng.index(max_size);
  spec.m = 1 + rng.index(max_size);
  spec.density = kDensities[rng.index(densities)];
  spec.zero_share = rng.uniform(0.0, max_zero);
  spec.dyadic = rng.chance(dyadic);
  return bench::random_timing_problem(rng, spec);
}

}  // namespace

TEST_CASE("brute-force search agrees with full enumeration of orientations", "[timing][fast]") {
  Rng rng(77);
  int compared = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const auto p = small_problem(rng, 4, 9, 0.5, 0.5);
    const auto all = enumerate_orientations(p, 11);
    if (all.status == SolveStatus::IterationLimit) continue;
    const auto bb = brute_force(p);
    INFO(describe(p));
    REQUIRE(bb.status == all.status);
    if (all.status == SolveStatus::Optimal) REQUIRE(close(bb.makespan, all.makespan, 1e-12));
    ++compared;
  }
  CHECK(compared > 300);
}

TEST_CASE("exact solver agrees with the CBC MILP on small random problems", "[timing][fast]") {
  CoordinationSolver solver;
  Rng rng(4242);
  int optimal = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const auto p = small_problem(rng, 7, 7, 0.4, 0.3);
    const auto exact = solver.solve(p);
    TimingMilpOptions opt;
    opt.stop = Termination::after_seconds(20.0);
    const auto milp = solve_timed_event_milp(p, opt);
    INFO(describe(p));
    REQUIRE(milp.status != SolveStatus::TimeLimit);
    REQUIRE(milp.status == exact.status);
    if (exact.status != SolveStatus::Optimal) continue;
    REQUIRE(close(milp.makespan, exact.makespan, 1e-6));
    const auto err = check_schedule(p, milp, 1e-6);
    INFO((err ? *err : std::string("ok")));
    REQUIRE(!err);
    ++optimal;
  }
  CHECK(optimal > 150);
}

TEST_CASE("exact solver is consistent on larger cell-like problems", "[timing][fast]") {
  CoordinationSolver solver;
  Rng rng(99);
  for (int trial = 0; trial < 200; ++trial) {
    const auto p = bench::random_cell_like_problem(rng, 9 + 2 * rng.index(20));
    const auto s = solver.solve(p);
    INFO(describe(p));
    if (s.status == SolveStatus::Infeasible) continue;
    REQUIRE(s.status == SolveStatus::Optimal);
    const auto err = check_schedule(p, s, 1e-9);
    INFO((err ? *err : std::string("ok")));
    REQUIRE(!err);
    // Never better than the conflict-free bound.
    double xa = 0, yb = 0;
    for (double v : p.a()) xa += v;
    for (double v : p.b()) yb += v;
    REQUIRE(s.makespan >= std::max(xa, yb) - 1e-9);
  }
}
