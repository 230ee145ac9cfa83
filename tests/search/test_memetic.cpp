// The memetic search on exact makespans.
#include <catch2/catch.hpp>

#include "bench/random_problems.hpp"
#include "core/errors.hpp"
#include "core/rng.hpp"
#include "model/generators.hpp"
#include "model/verify.hpp"
#include "solvers/search/memetic.hpp"
#include "solvers/seed/sync_ga.hpp"

using namespace duet;

namespace {

struct Setup {
  Instance instance;
  ConflictRelation relation;
  std::vector<Plan> initial;
  // The start plans: the `keep_best` best of a short synchronized GA.
  explicit Setup(Instance inst, int keep_best = 10, int ga_moves = 500)
      : instance(std::move(inst)), relation(instance, {}) {
    const SyncEvaluator eval(instance, relation);
    SyncGaOptions o;
    o.generations = 3;
    o.population = 8;
    o.offspring = 8;
    o.local_search_moves = ga_moves;
    o.keep_best = keep_best;
    for (const SyncPlan& sp : run_sync_ga(eval, o, Termination::never(), nullptr).best)
      initial.push_back(plan_of(instance, sp));
  }
};

MemeticOptions quick(std::uint64_t seed) {
  MemeticOptions o;
  o.seed = seed;
  o.population = 6;
  o.local_search_moves = 150;
  return o;
}

}  // namespace

TEST_CASE("memetic: reproducible, never worse than its start, every plan verified", "[search]") {
  const Setup s(random_cell(30, 4, 0.3));
  REQUIRE_FALSE(s.initial.empty());
  ExactPlanTimer t1(s.instance, s.relation), t2(s.instance, s.relation);
  double best_start = std::numeric_limits<double>::infinity();
  for (const Plan& p : s.initial) best_start = std::min(best_start, t1.makespan(p));
  const Termination children = Termination::after_iterations(25);
  const MemeticResult x = run_memetic(t1, s.initial, quick(5), children, nullptr);
  const MemeticResult y = run_memetic(t2, s.initial, quick(5), children, nullptr);
  CHECK(x.best == y.best);
  CHECK(x.makespan == y.makespan);
  CHECK(x.status == SolveStatus::IterationLimit);  // the children limit ended it
  CHECK(x.makespan <= best_start + 1e-12);
  CHECK_NOTHROW(validate_plan(s.instance, x.best));
  const TimedEventSchedule sched = t1.schedule(x.best);
  REQUIRE(sched.status == SolveStatus::Optimal);
  CHECK(sched.makespan == Approx(x.makespan).epsilon(1e-12));
  const VerifyReport rep =
      verify_schedule(s.instance, s.relation, x.best,
                      schedule_from_starts(s.instance, x.best, sched.start_a, sched.start_b));
  INFO((rep.ok() ? "" : rep.errors.front()));
  CHECK(rep.ok());
  // The busy-time bound holds: exact >= the longer arm's busy time.
  CHECK(x.makespan >= t1.relaxed(x.best) - 1e-9);
  // The history only improves.
  for (std::size_t k = 1; k < x.history.size(); ++k)
    CHECK(x.history[k].second < x.history[k - 1].second);
}

TEST_CASE("memetic: start plans screened by their busy-time bound, the best kept", "[search]") {
  Setup s(random_cell(30, 4, 0.3), 30);
  Rng rng(3);
  for (int k = 0; k < 30; ++k) s.initial.push_back(bench::random_plan(s.instance, rng));
  ExactPlanTimer fresh(s.instance, s.relation), timer(s.instance, s.relation);
  double best = std::numeric_limits<double>::infinity();
  for (const Plan& p : s.initial) best = std::min(best, fresh.makespan(p));
  REQUIRE(std::isfinite(best));
  MemeticOptions o = quick(1);
  o.population = 3;
  o.local_search_moves = 0;  // the result is the best start plan
  const MemeticResult r =
      run_memetic(timer, s.initial, o, Termination::after_iterations(0), nullptr);
  CHECK(r.makespan == Approx(best).epsilon(1e-12));
  CHECK(fresh.makespan(r.best) == Approx(best).epsilon(1e-12));
  // Plans whose bound exceeds the population's worst makespan were not timed.
  CHECK(r.evaluations < s.initial.size());
}

TEST_CASE("memetic: a stop keeps the best plan found", "[search]") {
  const Setup s(random_cell(20, 8, 0.0));
  ExactPlanTimer timer(s.instance, s.relation);
  std::uint64_t polls = 0;
  const Termination stop(
      [&polls] { return ++polls > 40 ? StopReason::TimeLimit : StopReason::None; });
  const MemeticResult r = run_memetic(timer, s.initial, quick(1),
                                      stop || Termination::after_iterations(1000000), nullptr);
  CHECK(r.status == SolveStatus::TimeLimit);
  CHECK(std::isfinite(r.makespan));
  CHECK_NOTHROW(validate_plan(s.instance, r.best));
}

TEST_CASE("memetic: no timed start is an outcome without a plan, saying why", "[search]") {
  const Setup s(random_cell(10, 2, 0.0));
  ExactPlanTimer timer(s.instance, s.relation);
  const MemeticResult none =
      run_memetic(timer, {}, quick(1), Termination::after_iterations(5), nullptr);
  CHECK_FALSE(none.has_plan());
  CHECK(none.status == SolveStatus::NotFound);
  // Stopped before the first start plan was timed: the stop's status, and no plan.
  const MemeticResult cut =
      run_memetic(timer, s.initial, quick(1), Termination::after_seconds(0.0), nullptr);
  CHECK_FALSE(cut.has_plan());
  CHECK(cut.status == SolveStatus::TimeLimit);
  CHECK(cut.evaluations == 0);
}

TEST_CASE("memetic: counts each operator's applications and improvements", "[search]") {
  for (const double restricted : {0.3, 1.0}) {
    const Setup setup(random_cell(16, 4, restricted), 6, SyncGaOptions{}.local_search_moves);
    const std::vector<Plan>& initial = setup.initial;
    ExactPlanTimer timer(setup.instance, setup.relation);
    MemeticOptions o;
    o.population = 4;
    o.local_search_moves = 100;
    const MemeticResult r =
        run_memetic(timer, initial, o, Termination::after_iterations(20), nullptr);
    REQUIRE(r.operators.size() == 6);
    std::vector<std::string> names;
    for (const auto& s : r.operators) names.push_back(s.name);
    CHECK(names == std::vector<std::string>{"relocate", "swap", "reverse", "hand-over", "exchange",
                                            "ruin-and-recreate"});
    std::uint64_t applied = 0, improved = 0;
    for (const auto& s : r.operators) {
      CHECK(s.improved <= s.applied);
      applied += s.applied;
      improved += s.improved;
    }
    const std::uint64_t local = applied - r.operators.back().applied;
    // Each improved member runs local_search_moves moves; skipped moves were applied.
    CHECK(local <=
          static_cast<std::uint64_t>((o.population + r.generations) * o.local_search_moves));
    CHECK(r.skipped <= local);
    CHECK(r.operators.back().applied <= static_cast<std::uint64_t>(r.generations));
    CHECK(local > 0);
    CHECK(improved > 0);
    if (restricted == 1.0) {  // no shared task: nothing to hand over or exchange
      CHECK(r.operators[3].applied == 0);
      CHECK(r.operators[4].applied == 0);
    }
  }
}
