#pragma once
// Small, deterministic solve options and a control that never stops, shared by the library
// tests of solve() on two arms (test_solve.cpp) and on K arms (test_cell_solve.cpp): one library
// call, one lane.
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
  return o;
}

inline SolveControl no_progress() {
  SolveControl c;
  c.stop = Termination::never();
  return c;
}

}  // namespace duet::test
