// Synchronized plans, the GA, the heuristic and the verifier on real cells.
#include <catch2/catch.hpp>
#include <functional>
#include <limits>

#include "bench/random_problems.hpp"
#include "core/rng.hpp"
#include "model/generators.hpp"
#include "model/problem_builder.hpp"
#include "model/verify.hpp"
#include "solvers/seed/paper_heuristic.hpp"
#include "solvers/seed/sync_ga.hpp"
#include "solvers/timing/coordination.hpp"

using namespace duet;

namespace {

struct Cell {
  Instance instance;
  ConflictRelation relation;
  SyncEvaluator eval;
  explicit Cell(Instance i)
      : instance(std::move(i)), relation(instance, {}), eval(instance, relation) {}
};

const Cell& paper_cell() {
  static const Cell cell(paper102());
  return cell;
}

SyncGaOptions quick_ga(std::uint64_t seed, int keep) {
  SyncGaOptions o;
  o.seed = seed;
  o.generations = 4;
  o.population = 10;
  o.offspring = 10;
  o.local_search_moves = 800;
  o.keep_best = keep;
  return o;
}

// Every interleaving of the two move lists (both move, only A, only B), by recursion.
void enumerate(const SyncEvaluator& eval, const std::array<std::vector<int>, kPaperArms>& dest,
               std::size_t i, std::size_t j, SyncPlan& cur,
               const std::function<void(const SyncPlan&)>& visit) {
  if (i == dest[0].size() && j == dest[1].size()) {
    visit(cur);
    return;
  }
  auto step = [&](int a, int b, std::size_t ni, std::size_t nj) {
    cur.steps[0].push_back(a);
    cur.steps[1].push_back(b);
    enumerate(eval, dest, ni, nj, cur, visit);
    cur.steps[0].pop_back();
    cur.steps[1].pop_back();
  };
  if (i < dest[0].size() && j < dest[1].size()) step(dest[0][i], dest[1][j], i + 1, j + 1);
  if (i < dest[0].size()) step(dest[0][i], kIdle, i + 1, j);
  if (j < dest[1].size()) step(kIdle, dest[1][j], i, j + 1);
}

}  // namespace

TEST_CASE("the DP alignment is the best synchronized layout of fixed sequences", "[seed][fast]") {
  const Cell cell(random_cell(10, 77, 0.0));
  Rng rng(5);
  int with_conflicts = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Plan plan = bench::random_plan(cell.instance, rng);
    // Keep the enumeration small: at most 4 + 4 tasks.
    if (plan.tasks[0].size() > 4 || plan.tasks[1].size() > 4) continue;
    std::array<std::vector<int>, kPaperArms> dest;
    for (int a = 0; a < kPaperArms; ++a) {
      for (const int t : plan.tasks[a]) dest[a].push_back(cell.instance.nodes(a).node_of_task[t]);
      if (!plan.tasks[a].empty()) dest[a].push_back(0);
    }
    std::pair<int, double> best{std::numeric_limits<int>::max(), 0.0};
    SyncPlan cur;
    enumerate(cell.eval, dest, 0, 0, cur, [&](const SyncPlan& p) {
      const SyncEvaluation e = cell.eval.evaluate(p);
      if (std::make_pair(e.conflicts, e.makespan) < best) best = {e.conflicts, e.makespan};
    });
    const SyncEvaluation dp = cell.eval.evaluate(cell.eval.align(plan));
    CHECK(dp.conflicts == best.first);
    CHECK(dp.makespan == Approx(best.second).epsilon(1e-12));
    CHECK(plan_of(cell.instance, cell.eval.align(plan)) == plan);
    with_conflicts += best.first > 0;
  }
  CHECK(with_conflicts < 60);
}

TEST_CASE("the GA is reproducible and returns distinct feasible plans, best first", "[seed]") {
  const Cell& cell = paper_cell();
  const SyncGaResult x = run_sync_ga(cell.eval, quick_ga(3, 20), Termination::never(), nullptr);
  const SyncGaResult y = run_sync_ga(cell.eval, quick_ga(3, 20), Termination::never(), nullptr);
  REQUIRE(x.best.size() == 20);
  CHECK(x.best == y.best);
  CHECK(x.evaluations == y.evaluations);
  CHECK(x.status == SolveStatus::Feasible);
  for (std::size_t i = 0; i < x.best.size(); ++i) {
    const SyncEvaluation e = cell.eval.evaluate(x.best[i]);
    CHECK(e.feasible());
    CHECK(e.makespan == Approx(x.makespans[i]).epsilon(1e-12));
    if (i > 0) CHECK(x.makespans[i - 1] <= x.makespans[i]);
    for (std::size_t j = 0; j < i; ++j) CHECK_FALSE(x.best[i] == x.best[j]);
    CHECK_NOTHROW(validate_plan(cell.instance, plan_of(cell.instance, x.best[i])));
  }
}

TEST_CASE("a stopped GA still returns its best plan", "[seed]") {
  const Cell& cell = paper_cell();
  std::uint64_t polls = 0;
  const Termination stop(
      [&polls] { return ++polls > 15 ? StopReason::TimeLimit : StopReason::None; });
  const SyncGaResult r = run_sync_ga(cell.eval, quick_ga(1, 5), stop, nullptr);
  CHECK(r.status == SolveStatus::TimeLimit);
  CHECK_FALSE(r.best.empty());
}

TEST_CASE("sync, paper and exact schedules of GA plans all pass the verifier, in order",
          "[seed][fast]") {
  const Cell& cell = paper_cell();
  const SyncGaResult ga = run_sync_ga(cell.eval, quick_ga(9, 12), Termination::never(), nullptr);
  REQUIRE_FALSE(ga.best.empty());
  CoordinationSolver exact;
  int improved = 0;
  for (const SyncPlan& sp : ga.best) {
    const Plan plan = plan_of(cell.instance, sp);
    const Schedule sync = sync_schedule(cell.eval, sp);
    const PaperResult paper = paper_heuristic(cell.eval, sp);
    const TimedEventSchedule opt =
        exact.solve(timed_event_problem(cell.instance, cell.relation, plan));
    REQUIRE(opt.status == SolveStatus::Optimal);
    const Schedule ex = schedule_from_starts(cell.instance, plan, opt.start_a, opt.start_b);
    for (const Schedule* s : {&sync, &paper.schedule, &ex}) {
      const VerifyReport rep = verify_schedule(cell.instance, cell.relation, plan, *s);
      INFO((rep.ok() ? "" : rep.errors.front()));
      CHECK(rep.ok());
    }
    CHECK(sync.makespan == Approx(cell.eval.evaluate(sp).makespan).epsilon(1e-12));
    CHECK(paper.schedule.makespan == Approx(paper.timing.end).epsilon(1e-12));
    CHECK(paper.timing.end <= sync.makespan + 1e-9);  // the heuristic never worsens a plan
    CHECK(opt.makespan <= paper.timing.end + 1e-9);   // the exact timing is the optimum
    improved += paper.timing.end < sync.makespan - 1e-9;
  }
  CHECK(improved > 0);
}

TEST_CASE("the verifier rejects tampered schedules", "[seed][verify][fast]") {
  const Cell& cell = paper_cell();
  const SyncGaResult ga = run_sync_ga(cell.eval, quick_ga(2, 1), Termination::never(), nullptr);
  REQUIRE_FALSE(ga.best.empty());
  const Plan plan = plan_of(cell.instance, ga.best[0]);
  const Schedule good = paper_heuristic(cell.eval, ga.best[0]).schedule;
  REQUIRE(verify_schedule(cell.instance, cell.relation, plan, good).ok());
  auto rejects = [&](const Plan& p, const Schedule& s, const std::string& what) {
    const VerifyReport rep = verify_schedule(cell.instance, cell.relation, p, s);
    REQUIRE_FALSE(rep.ok());
    INFO(rep.errors.front());
    CHECK(rep.errors.front().find(what) != std::string::npos);
  };
  {  // a shifted start: the operation no longer lasts its travel time
    Schedule s = good;
    s.ops[0][3].start += 0.01;
    rejects(plan, s, "lasts");
  }
  {  // an operation moved before the previous one ends
    Schedule s = good;
    s.ops[1][4].start -= 0.5;
    s.ops[1][4].end -= 0.5;
    rejects(plan, s, "before the previous one ends");
  }
  {  // a swapped task: the sequence no longer matches the moves
    Plan p = plan;
    std::swap(p.tasks[0][1], p.tasks[0][2]);
    rejects(p, good, "expected a move");
  }
  {  // a task dropped from the plan
    Plan p = plan;
    p.tasks[1].pop_back();
    rejects(p, good, "is done 0 times");
  }
  {  // a wrong makespan
    Schedule s = good;
    s.makespan -= 0.1;
    rejects(plan, s, "makespan");
  }
  {  // a colliding overlap: both arms run their chains back to back from time 0, as if alone
    std::vector<double> sa, sb;
    double t = 0.0;
    for (const auto& op : operation_chain(cell.instance, 0, plan.tasks[0]))
      sa.push_back(std::exchange(t, t + op.end - op.start));
    t = 0.0;
    for (const auto& op : operation_chain(cell.instance, 1, plan.tasks[1]))
      sb.push_back(std::exchange(t, t + op.end - op.start));
    rejects(plan, schedule_from_starts(cell.instance, plan, sa, sb), "collision");
  }
}

TEST_CASE("GA plans keep one home step per serving arm on cells of a few tasks", "[seed]") {
  // A hand-over can empty an arm or give a task to an arm with none; the home return must
  // follow (once caught only by the verifier, on tests/data/tiny.json).
  for (const std::uint64_t seed : {1, 2, 3, 4, 5, 6}) {
    const Instance inst = random_cell(5, seed, seed % 2 ? 0.0 : 0.4);
    const ConflictRelation rel(inst, {});
    const SyncEvaluator eval(inst, rel);
    SyncGaOptions o = quick_ga(seed, 3);
    o.keep_best = 20;
    const SyncGaResult r = run_sync_ga(eval, o, Termination::never(), nullptr);
    for (const SyncPlan& sp : r.best) {
      const Plan plan = plan_of(inst, sp);
      const VerifyReport rep = verify_schedule(inst, rel, plan, sync_schedule(eval, sp));
      INFO(seed << (rep.ok() ? "" : ": " + rep.errors.front()));
      CHECK(rep.ok());
    }
  }
}
