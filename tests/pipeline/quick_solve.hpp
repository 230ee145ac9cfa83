#pragma once
// Small, deterministic solve options and a control that never stops, shared by the library
// tests of solve() on two arms (test_solve.cpp) and on K arms (test_cell_solve.cpp): one library
// call, one lane.
#include <catch2/catch.hpp>

#include <chrono>

#include "model/verify.hpp"
#include "solvers/pipeline/solve.hpp"

namespace duet::test {

// A few GA generations, short relaxation runs and a 30-child search: seconds, not minutes.
inline SolveOptions quick_solve(Method m, std::uint64_t seed = 1) {
  SolveOptions o;
  o.method = m;
  o.seed = seed;
  o.plans = 6;
  o.children = 30;
  o.ga.generations = 4;
  o.ga.population = 8;
  o.ga.offspring = 8;
  o.ga.local_search_moves = 300;
  o.relaxation.iterations = 200;
  o.memetic.population = 4;
  o.memetic.local_search_moves = 60;
  o.bound_time = 1.0;
  if (m == Method::Optimal) o.time_limit = 2.0;  // its branch and bound runs until the limit
  return o;
}

inline SolveControl no_progress() {
  SolveControl c;
  c.stop = Termination::never();
  return c;
}

// A memetic solve of `cell` that only its 2-second limit stops, checked against the limit
// (5 % + 0.5 s), its status and the verifier; returns it for the caller's own checks.
template <class Conflicts>
SolveResult two_second_solve(const Instance& cell, const Conflicts& conflicts) {
  SolveOptions o = quick_solve(Method::Memetic);
  o.children = SolveOptions{}.children;  // only the clock stops it
  o.time_limit = 2.0;
  const auto t0 = std::chrono::steady_clock::now();
  SolveResult r = solve(cell, conflicts, o, no_progress());
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() <
        2.0 * 1.05 + 0.5);
  CHECK(r.status == SolveStatus::TimeLimit);
  REQUIRE(r.has_plan());
  CHECK(verify_schedule(cell, conflicts, r.file->plan, r.file->schedule).ok());
  return r;
}

}  // namespace duet::test
