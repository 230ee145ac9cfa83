// The bound-pruned exact solver against the unpruned reference (reference_makespan) on
// cell-like problems and on real paper102 plans, with the measured time per solve reported
// (no timing assertions: timings on a shared machine are not reproducible).
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "bench/random_problems.hpp"
#include "core/rng.hpp"
#include "model/generators.hpp"
#include "model/plan.hpp"
#include "model/problem_builder.hpp"
#include "solvers/timing/coordination.hpp"
#include "tests/timing/reference_coordination.hpp"

using namespace duet;

namespace {

using Clock = std::chrono::steady_clock;

bool same(double x, double y) {
  if (std::isinf(x) || std::isinf(y)) return std::isinf(x) && std::isinf(y);
  return std::abs(x - y) <= 1e-9 * std::max(1.0, std::abs(y));
}

struct Timing {
  double solver_s = 0, reference_s = 0;
  int count = 0;
};

// Compares makespan(), solve() and the reference on one problem; accumulates the times.
void check_against_reference(CoordinationSolver& solver, const TimedEventProblem& p, Timing& t) {
  const auto t0 = Clock::now();
  const double mk = solver.makespan(p);
  const auto t1 = Clock::now();
  const double ref = reference_makespan(p);
  const auto t2 = Clock::now();
  t.solver_s += std::chrono::duration<double>(t1 - t0).count();
  t.reference_s += std::chrono::duration<double>(t2 - t1).count();
  ++t.count;
  INFO(p.to_json().dump());
  REQUIRE(same(mk, ref));
  const auto s = solver.solve(p);
  if (std::isinf(ref)) {
    REQUIRE(s.status == SolveStatus::Infeasible);
    return;
  }
  REQUIRE(s.status == SolveStatus::Optimal);
  REQUIRE(s.makespan == mk);
  const auto err = check_schedule(p, s, 1e-9);
  INFO((err ? *err : std::string("ok")));
  REQUIRE(!err);
}

std::string report(const Timing& t) {
  return std::to_string(t.count) +
         " problems: " + std::to_string(1e6 * t.solver_s / std::max(1, t.count)) +
         " us per solve, reference " + std::to_string(1e6 * t.reference_s / std::max(1, t.count)) +
         " us";
}

}  // namespace

TEST_CASE("bound-pruned solver equals the reference on cell-like problems", "[timing]") {
  CoordinationSolver solver;
  Rng rng(31337);
  Timing t;
  int infeasible = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int ops = 20 + static_cast<int>(rng.index(41));  // 20..60 ops per chain
    // Denser (lower threshold) problems are often infeasible; both kinds are compared.
    const double threshold = rng.uniform(1.1, 1.9);
    const auto p = bench::random_cell_like_problem(rng, ops, threshold);
    check_against_reference(solver, p, t);
    if (std::isinf(solver.makespan(p))) ++infeasible;
  }
  WARN("cell-like 20..60 ops, " << report(t) << ", infeasible " << infeasible);
  CHECK(infeasible > 30);
  CHECK(infeasible < 2900);
}

TEST_CASE("bound-pruned solver equals the reference on general random problems", "[timing][fast]") {
  CoordinationSolver solver;
  Rng rng(8080);
  Timing t;
  for (int trial = 0; trial < 3000; ++trial) {
    bench::RandomTimingSpec spec;
    spec.n = 1 + static_cast<int>(rng.index(40));
    spec.m = 1 + static_cast<int>(rng.index(40));
    spec.density = rng.chance(0.5) ? rng.uniform(0.0, 0.05) : rng.uniform(0.0, 0.3);
    spec.zero_share = rng.chance(0.5) ? 0.0 : rng.uniform(0.1, 0.6);
    spec.dyadic = rng.chance(0.5);
    spec.end_conflicts = rng.chance(0.2);
    check_against_reference(solver, bench::random_timing_problem(rng, spec), t);
  }
  WARN("general random, " << report(t));
}

TEST_CASE("bound-pruned solver equals the reference on paper102 plans", "[timing]") {
  const Instance inst = paper102();
  const ConflictRelation rel(inst, {});
  CoordinationSolver solver;
  Rng rng(2718);
  Timing random_plans, perturbed;
  Plan base(2);
  for (int trial = 0; trial < 150; ++trial) {
    const Plan plan = bench::random_plan(inst, rng);
    if (trial == 0) base = plan;
    check_against_reference(solver, timed_event_problem(inst, rel, plan), random_plans);
  }
  // Local-search-like neighbours of one plan: a few swaps inside a sequence.
  for (int trial = 0; trial < 150; ++trial) {
    Plan plan = base;
    for (int k = 0; k < 1 + static_cast<int>(rng.index(3)); ++k) {
      auto& s = plan.tasks[rng.index(2)];
      if (s.size() < 2) continue;
      const int size = static_cast<int>(s.size());
      std::swap(s[rng.index(size)], s[rng.index(size)]);
    }
    check_against_reference(solver, timed_event_problem(inst, rel, plan), perturbed);
  }
  WARN("paper102 random plans, " << report(random_plans));
  WARN("paper102 swap neighbours, " << report(perturbed));
}

TEST_CASE("a cutoff returns the optimum when it is below, +infinity when above", "[timing][fast]") {
  CoordinationSolver solver;
  Rng rng(4242);
  int below = 0, above = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    bench::RandomTimingSpec spec;
    spec.n = 1 + static_cast<int>(rng.index(30));
    spec.m = 1 + static_cast<int>(rng.index(30));
    spec.density = rng.uniform(0.0, 0.2);
    spec.zero_share = rng.chance(0.5) ? 0.0 : 0.3;
    spec.dyadic = rng.chance(0.5);
    const auto p = bench::random_timing_problem(rng, spec);
    const double ref = reference_makespan(p);
    if (std::isinf(ref)) {
      CHECK(std::isinf(solver.makespan(p, 1e9)));
      continue;
    }
    // Cutoffs around the optimum, including exactly at it.
    for (const double f : {0.5, 0.9, 0.999, 1.0, 1.001, 1.2, 3.0}) {
      const double cutoff = f * ref;
      const double mk = solver.makespan(p, cutoff);
      INFO(" cutoff " << cutoff << " mk " << mk << " ref " << ref << " f " << f);
      if (ref <= cutoff) {
        ++below;
        CHECK(same(mk, ref));
      } else if (ref > cutoff * (1 + 1e-8)) {
        ++above;
        CHECK(std::isinf(mk));
      }
    }
  }
  CHECK(below > 1000);
  CHECK(above > 1000);
}
