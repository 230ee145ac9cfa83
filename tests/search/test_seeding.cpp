// Start plans from the collision-free relaxation.
#include <catch2/catch.hpp>
#include <cmath>

#include "model/generators.hpp"
#include "model/relaxation.hpp"
#include "solvers/bounds/bounds.hpp"
#include "solvers/search/plan_timer.hpp"
#include "solvers/search/seeding.hpp"

using namespace duet;

TEST_CASE("relaxation start plans: valid, deterministic, timed no better than the bound",
          "[search]") {
  const Instance inst = paper102();
  const ConflictRelation rel(inst, {});
  RelaxationSeedOptions o;
  o.runs = 2;
  o.iterations = 300;
  const auto plans = relaxation_plans(inst, o, Termination::never());
  REQUIRE(plans.size() >= 4);  // each run's tours in their four direction combinations
  CHECK(plans == relaxation_plans(inst, o, Termination::never()));
  BoundOptions bo;
  bo.time_limit = 5;
  bo.branch_and_cut = false;
  const double lb = compute_bounds(relaxation_of(inst), bo).lower_bound;
  ExactPlanTimer timer(inst, rel);
  int feasible = 0;
  for (const Plan& p : plans) {
    validate_plan(inst, p);  // every task once, by an arm that reaches it
    const double busy = timer.relaxed(p);
    const double ms = timer.makespan(p);
    CHECK(busy >= lb - 1e-9);  // the relaxation's bound holds for its own tours
    if (std::isfinite(ms)) {
      ++feasible;
      CHECK(ms >= busy - 1e-9);  // waiting only adds
    }
  }
  CHECK(feasible > 0);
}
