// The exact solver of small cells (solvers/optimal/plan_search.hpp) against a full enumeration:
// every assignment and order of the tasks, each plan timed by the brute-force references of
// tests/timing (which share no code with the solvers), on random, crossing and three-arm cells.
#include <catch2/catch.hpp>
#include <functional>

#include "model/generators.hpp"
#include "model/problem_builder.hpp"
#include "model/verify.hpp"
#include "solvers/bounds/collision_cuts.hpp"
#include "solvers/optimal/plan_search.hpp"
#include "tests/timing/brute_force.hpp"
#include "tests/timing/multi_chain_brute_force.hpp"

using namespace duet;

namespace {

// Every plan: task t is inserted, in index order, at every position of the sequence of every
// arm that serves it, so each plan is built exactly once.
void for_each_plan(const Instance& inst, const std::function<void(const Plan&)>& visit) {
  Plan plan(inst.num_arms());
  std::function<void(int)> assign = [&](int t) {
    if (t == inst.num_tasks()) return visit(plan);
    for (int k = 0; k < inst.num_arms(); ++k) {
      if (!inst.serves(k, t)) continue;
      auto& seq = plan.tasks[k];
      for (std::size_t at = 0; at <= seq.size(); ++at) {
        seq.insert(seq.begin() + static_cast<std::ptrdiff_t>(at), t);
        assign(t + 1);
        seq.erase(seq.begin() + static_cast<std::ptrdiff_t>(at));
      }
    }
  };
  assign(0);
}

// The busiest arm's moves and works: no timing of the plan is shorter.
double busy_time(const Instance& inst, const Plan& plan) {
  double busy = 0.0;
  for (int k = 0; k < inst.num_arms(); ++k) {
    double mine = 0.0;
    for (const Operation& op : operation_chain(inst, k, plan.tasks[k])) mine += op.end - op.start;
    busy = std::max(busy, mine);
  }
  return busy;
}

struct Enumerated {
  double optimum = std::numeric_limits<double>::infinity();  // +inf: every plan deadlocks
  double relaxed = std::numeric_limits<double>::infinity();  // the least busy time
  Plan plan;
  std::uint64_t plans = 0;
};

// Each plan timed by the brute force, unless its busy time is already not below the best.
Enumerated enumerate_plans(const Instance& inst, const CellConflicts& cc) {
  Enumerated e;
  for_each_plan(inst, [&](const Plan& plan) {
    ++e.plans;
    const double busy = busy_time(inst, plan);
    e.relaxed = std::min(e.relaxed, busy);
    if (busy >= e.optimum) return;
    double makespan = std::numeric_limits<double>::infinity();
    if (inst.num_arms() == 2) {
      const TimedEventSchedule s = brute_force(timed_event_problem(inst, cc.two_arm(), plan));
      REQUIRE((s.status == SolveStatus::Optimal || s.status == SolveStatus::Infeasible));
      makespan = s.makespan;
    } else {
      const MultiChainSchedule s = brute_force_multi_chain(multi_chain_problem(inst, cc, plan));
      REQUIRE((s.status == SolveStatus::Optimal || s.status == SolveStatus::Infeasible));
      makespan = s.makespan;
    }
    if (makespan < e.optimum) e.optimum = makespan, e.plan = plan;
  });
  return e;
}

ConflictOptions one_thread() {
  ConflictOptions o;
  o.threads = 1;
  return o;
}

// The search proves the enumeration's optimum, its plan's timing is valid, and its bounds lie
// below the optimum.
struct Tally {
  int deadlocked = 0;       // every plan deadlocks
  int collisions_bind = 0;  // the optimum exceeds the collision-free optimum
  int cuts_help = 0;        // the conflict-clique LP exceeds the collision-free optimum
  std::uint64_t plans = 0;
};

void check_cell(const Instance& inst, Tally& tally) {
  INFO(inst.name() << ", " << inst.num_tasks() << " tasks");
  const CellConflicts cc(inst, one_thread());
  const Enumerated e = enumerate_plans(inst, cc);
  tally.plans += e.plans;
  const PlanSearchResult r = search_plans(inst, cc, {}, Termination::never());
  const double tol = 1e-9 * std::max(1.0, e.optimum);
  if (!std::isfinite(e.optimum)) {
    ++tally.deadlocked;
    CHECK(r.status == SolveStatus::Infeasible);
    CHECK(!r.plan);
    return;
  }
  REQUIRE(r.status == SolveStatus::Optimal);
  REQUIRE(r.plan);
  CHECK(r.upper == Approx(e.optimum).epsilon(1e-9));
  CHECK(r.lower <= e.optimum + tol);
  CHECK(r.lower >= e.optimum - 2 * tol);
  CHECK(r.root_bound <= e.optimum + tol);
  // The timing is checked against the plan's own problem, and the search times no plan twice.
  CHECK(!check_schedule(multi_chain_problem(inst, cc, *r.plan), r.timing));
  CHECK(r.leaves <= e.plans);
  const Schedule s = schedule_from_starts(inst, *r.plan, r.timing.start);
  const VerifyReport v = verify_schedule(inst, cc, *r.plan, s);
  CHECK(v.ok());
  // Where the optimum exceeds the least busy time of any plan (the collision-free optimum),
  // the collisions decide; counted, so that the test shows it covers such cells.
  if (e.optimum > e.relaxed * (1.0 + 1e-6)) ++tally.collisions_bind;
  // The bound that counts collisions never exceeds the optimum.
  RoutingSolution tours;
  tours.tours = e.plan.tasks;
  const CollisionBoundResult lb = collision_bound(inst, cc, tours, true);
  CHECK(lb.lp.bound <= e.optimum + tol);
  REQUIRE(lb.bc);
  CHECK(lb.bc->lower_bound <= e.optimum + tol);
  CHECK(lb.bc->status == SolveStatus::Optimal);
  CHECK(lb.bound >= lb.lp.bound);
  if (lb.bound > e.relaxed * (1.0 + 1e-6)) ++tally.cuts_help;
  // Started from the optimal plan, and cut short by a node limit: the bound still holds.
  const PlanSearchResult from = search_plans(inst, cc, {e.plan}, Termination::never());
  CHECK(from.status == SolveStatus::Optimal);
  CHECK(from.upper == Approx(e.optimum).epsilon(1e-9));
  const PlanSearchResult cut = search_plans(inst, cc, {}, Termination::after_iterations(5));
  if (cut.status != SolveStatus::Optimal) {
    CHECK(cut.status == SolveStatus::IterationLimit);
    CHECK(cut.lower <= e.optimum + tol);
    if (cut.plan) CHECK(cut.upper >= e.optimum - tol);
  } else {
    CHECK(cut.upper == Approx(e.optimum).epsilon(1e-9));
  }
}

}  // namespace

TEST_CASE("plan search: the optimum of a full enumeration on 200 small cells", "[optimal]") {
  int cells = 0;
  Tally tally;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const int n = 3 + static_cast<int>(seed % 5);  // 3..7 tasks
    check_cell(random_cell(n, seed, 0.0), tally);
    check_cell(cross_cell(n, seed, 1.0, 500.0), tally);
    check_cell(cross_cell(n, seed + 100, seed % 2 ? 0.5 : 0.0, 500.0), tally);  // 0: all open
    // three arms, 3..6 tasks: shared tasks open to both neighbours, or half of them crossed
    check_cell(line_cell(3, 3 + static_cast<int>(seed % 4), seed, 0.0, seed % 2 ? 0.5 : 0.0),
               tally);
    cells += 4;
  }
  CHECK(cells == 200);
  // The crossing cells are why the solver exists: in many of them collisions decide, and the
  // conflict-clique cuts lift the bound above the collision-free optimum in some.
  CHECK(tally.collisions_bind >= 50);
  CHECK(tally.cuts_help >= 60);  // 91 with the lead term, 30-odd without it
  WARN(cells << " cells (" << tally.plans << " plans enumerated): collisions decide the optimum in "
             << tally.collisions_bind
             << ", the conflict-clique LP is above the collision-free optimum in "
             << tally.cuts_help << ", every plan deadlocks in " << tally.deadlocked);
}

TEST_CASE("plan search: tiny cells agree with the enumeration", "[optimal][fast]") {
  Tally tally;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    check_cell(cross_cell(4, seed, 1.0, 500.0), tally);
    check_cell(line_cell(3, 3, seed, 0.0, 0.5), tally);
  }
}
