#include "bench/timing_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/random_problems.hpp"
#include "core/hash.hpp"
#include "core/rng.hpp"
#include "core/termination.hpp"
#include "model/plan.hpp"
#include "model/plan_file.hpp"
#include "model/problem_builder.hpp"
#include "solvers/pipeline/stages.hpp"
#include "solvers/search/operators/registry.hpp"
#include "solvers/search/plan_timer.hpp"
#include "solvers/search/seeding.hpp"
#include "solvers/timing/coordination.hpp"
#include "solvers/timing/milp.hpp"
#include "solvers/timing/multi_chain.hpp"

namespace duet::bench {
namespace {

using Clock = std::chrono::steady_clock;

// Mean microseconds per makespan() over the problems (repeated for at least 0.2 s).
double us_per_solve(CoordinationSolver& solver, const std::vector<TimedEventProblem>& ps) {
  double sink = 0;
  int reps = 0;
  const auto t0 = Clock::now();
  do {
    for (const auto& p : ps) sink += solver.makespan(p);
    ++reps;
  } while (std::chrono::duration<double>(Clock::now() - t0).count() < 0.2);
  if (sink == -1) std::printf("?");
  return 1e6 * std::chrono::duration<double>(Clock::now() - t0).count() /
         (reps * static_cast<double>(ps.size()));
}

struct MilpComparison {
  int total = 0, decided = 0, same = 0;  // decided: optimal or infeasible within the limit
  double exact_s = 0, milp_s = 0;        // summed seconds per problem
};

// The exact solver and the CBC MILP on the first `count` problems: same optimum (or both
// infeasible), and the time of each.
MilpComparison compare_with_milp(CoordinationSolver& solver,
                                 const std::vector<TimedEventProblem>& ps, int count,
                                 double milp_time_limit) {
  MilpComparison c;
  for (const auto& p : ps) {
    if (c.total >= count || Termination::interrupted().should_stop()) break;
    const TimedEventSchedule e = solver.solve(p);
    c.exact_s += 1e-6 * us_per_solve(solver, {p});
    TimingMilpOptions o;
    o.stop = Termination::after_seconds(milp_time_limit);
    const auto t1 = Clock::now();
    const auto mi = solve_timed_event_milp(p, o);
    c.milp_s += std::chrono::duration<double>(Clock::now() - t1).count();
    ++c.total;
    if (mi.status == SolveStatus::Optimal || mi.status == SolveStatus::Infeasible) ++c.decided;
    if ((mi.status == SolveStatus::Infeasible && e.status == SolveStatus::Infeasible) ||
        (mi.status == SolveStatus::Optimal && e.status == SolveStatus::Optimal &&
         std::abs(mi.makespan - e.makespan) <= 1e-6 * std::max(1.0, e.makespan)))
      ++c.same;
  }
  return c;
}

// The plans the pipeline and the search time: the GA's best plans, relocate/swap neighbours of
// the best one (what the local search evaluates), and random plans (dense conflicts).
void run_cell(const TimingBenchOptions& f) {
  const Instance instance = Instance::load(f.instance);
  const LoadedRelation loaded = load_relation(instance, f.relation);
  const ConflictRelation& rel = *loaded.relation;
  const SyncEvaluator eval(instance, rel);
  SyncGaOptions go = f.ga;
  go.seed = f.seed;  // as given, so that the table's plans stay those of earlier runs
  const SyncGaResult ga = run_ga_start(
      eval, go, 80, Termination::after_seconds(f.time_limit) || Termination::interrupted(),
      f.quiet ? nullptr : &std::cerr, Termination::interrupted());
  Rng rng(f.seed);
  std::vector<std::pair<std::string, std::vector<TimedEventProblem>>> rows(3);
  rows[0].first = "sync GA's best plans";
  for (const SyncPlan& sp : ga.best)
    rows[0].second.push_back(timed_event_problem(instance, rel, plan_of(instance, sp)));
  rows[1].first = "relocate/swap neighbours of the best";
  const Plan best = plan_of(instance, ga.best[0]);
  for (int k = 0; k < f.problems; ++k) {
    Plan p = best;
    auto& s = p.tasks[rng.index(2)];
    if (s.size() < 2) continue;
    const int size = static_cast<int>(s.size());
    const auto a = static_cast<std::size_t>(rng.index(size)),
               b = static_cast<std::size_t>(rng.index(size));
    if (rng.chance(0.5)) {
      std::swap(s[a], s[b]);
    } else {
      const int task = s[a];
      s.erase(s.begin() + static_cast<std::ptrdiff_t>(a));
      s.insert(s.begin() + static_cast<std::ptrdiff_t>(b), task);
    }
    rows[1].second.push_back(timed_event_problem(instance, rel, p));
  }
  rows[2].first = "random plans";
  for (int k = 0; k < f.problems; ++k)
    rows[2].second.push_back(timed_event_problem(instance, rel, bench::random_plan(instance, rng)));
  std::printf("\nPlans of %s (one core; MILP on the first %d of each row, limit %.0f s)\n\n",
              f.instance.c_str(), f.milp_problems, f.milp_time_limit);
  std::printf(
      "| plans | count | ops per arm (mean) | conflicts (mean) | us per solve | us to build the "
      "problem | MILP optimal | same optimum | MILP ms (mean) | speed ratio |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  CoordinationSolver solver;
  for (const auto& [name, ps] : rows) {
    if (ps.empty()) continue;
    double ops = 0, conflicts = 0;
    for (const auto& p : ps) {
      ops += 0.5 * (p.n() + p.m());
      conflicts += static_cast<double>(p.conflicts().size());
    }
    const double us = us_per_solve(solver, ps);
    // Building the problem (chains and the conflict lists from the relation), per plan.
    const auto tb = Clock::now();
    for (int k = 0; k < 20; ++k) {
      TimedEventProblem q = timed_event_problem(instance, rel, best);
      if (q.n() < 0) std::printf("?");
    }
    const double build_us = 1e6 * std::chrono::duration<double>(Clock::now() - tb).count() / 20;
    const MilpComparison c = compare_with_milp(solver, ps, f.milp_problems, f.milp_time_limit);
    const auto count = static_cast<double>(ps.size());
    std::printf("| %s | %zu | %.1f | %.0f | %.2f | %.2f | %d/%d | %d | %.1f | %.0f |\n",
                name.c_str(), ps.size(), ops / count, conflicts / count, us, build_us, c.decided,
                c.total, c.same, c.total ? 1e3 * c.milp_s / c.total : 0.0,
                c.exact_s > 0 ? c.milp_s / c.exact_s : 0.0);
    std::fflush(stdout);
  }
}

// Cells of three or more arms: the plans the K-arm search times (the relaxation's tours, random
// moves of the best one, random plans), each timed by the priority timing and by the exact branch
// and bound (limit --milp-time-limit), the priority timing's gap to the exact optimum reported.
void run_cell_k(const TimingBenchOptions& f, const Instance& instance) {
  const LoadedCell loaded = load_cell(instance, f.relation);
  const CellConflicts& cell = *loaded.conflicts;
  RelaxationSeedOptions so;
  so.seed = derive_seed(f.seed, kRelaxationSeed);
  const std::vector<Plan> tours = relaxation_plans(instance, so, Termination::interrupted());
  Rng rng(f.seed);
  std::vector<std::pair<std::string, std::vector<Plan>>> rows(3);
  rows[0] = {"relaxation tours, all directions", tours};
  rows[1].first = "local-search moves of the first tour";
  const auto moves = local_search_moves(instance);
  for (int k = 0; k < f.problems && !tours.empty(); ++k) {
    Plan p = tours.front();
    ArmTimes busy(instance.num_arms());
    const int arm = rng.index(instance.num_arms());
    if (moves[static_cast<std::size_t>(rng.index(static_cast<int>(moves.size())))]->apply(
            p, arm, busy, rng))
      rows[1].second.push_back(std::move(p));
  }
  rows[2].first = "random plans";
  for (int k = 0; k < std::min(f.problems, 50); ++k)
    rows[2].second.push_back(bench::random_plan(instance, rng));
  std::printf("\nPlans of %s, %d arms (one core; exact limit %.0f s per plan)\n\n",
              f.instance.c_str(), instance.num_arms(), f.milp_time_limit);
  std::printf(
      "| plans | count | ops per arm (mean) | conflicts (mean) | build us | priority us | exact ms "
      "(mean) | exact ms (max) | exact optimal | priority timed | priority gap to exact (mean) | "
      "(max) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  MultiChainSolver solver;
  for (const auto& [name, plans] : rows) {
    if (plans.empty()) continue;
    double ops = 0, conflicts = 0, build_s = 0, priority_s = 0, exact_s = 0, exact_max = 0;
    double gap_sum = 0, gap_max = 0;
    int optimal = 0, timed = 0, compared = 0;
    for (const Plan& plan : plans) {
      if (Termination::interrupted().should_stop()) return;
      const auto t0 = Clock::now();
      const MultiChainProblem p = multi_chain_problem(instance, cell, plan);
      const auto t1 = Clock::now();
      PriorityOptions po;
      po.lower_bound = 0.0;
      const MultiChainSchedule fast = solve_multi_chain_priority(p, po);
      const auto t2 = Clock::now();
      const MultiChainSchedule exact =
          solver.solve(p, Termination::after_seconds(f.milp_time_limit));
      const auto t3 = Clock::now();
      for (int k = 0; k < p.size(); ++k) ops += p.ops(k) / static_cast<double>(p.size());
      for (const ChainPair& pair : p.pairs())
        conflicts += static_cast<double>(pair.problem.conflicts().size());
      build_s += std::chrono::duration<double>(t1 - t0).count();
      priority_s += std::chrono::duration<double>(t2 - t1).count();
      const double e = std::chrono::duration<double>(t3 - t2).count();
      exact_s += e, exact_max = std::max(exact_max, e);
      optimal += exact.status == SolveStatus::Optimal;
      timed += fast.has_schedule();
      if (exact.status == SolveStatus::Optimal && fast.has_schedule()) {
        const double gap = (fast.makespan - exact.makespan) / exact.makespan;
        gap_sum += gap, gap_max = std::max(gap_max, gap), ++compared;
      }
    }
    const auto n = static_cast<double>(plans.size());
    std::printf(
        "| %s | %zu | %.1f | %.0f | %.0f | %.0f | %.2f | %.2f | %d | %d | %.2f %% | %.2f %% |\n",
        name.c_str(), plans.size(), ops / n, conflicts / n, 1e6 * build_s / n, 1e6 * priority_s / n,
        1e3 * exact_s / n, 1e3 * exact_max, optimal, timed,
        compared ? 100.0 * gap_sum / compared : 0.0, 100.0 * gap_max);
    std::fflush(stdout);
  }
}

void run(const TimingBenchOptions& f) {
  std::printf(
      "Exact solver (one core, solver object reused), %d random cell-like problems per row\n\n",
      f.problems);
  std::printf(
      "| ops per arm | conflicts (mean) | conflict share | feasible | us per solve | us per solve "
      "with schedule |\n");
  std::printf("|---|---|---|---|---|---|\n");
  CoordinationSolver solver;
  for (int ops : {25, 51, 101, 201, 1001}) {
    Rng rng(f.seed + static_cast<std::uint64_t>(ops));
    const int count = ops > 500 ? std::max(3, f.problems / 40) : f.problems;
    std::vector<TimedEventProblem> ps;
    double conflicts = 0;
    for (int k = 0; k < count; ++k) {
      ps.push_back(bench::random_cell_like_problem(rng, ops, f.threshold));
      conflicts += static_cast<double>(ps.back().conflicts().size());
    }
    int feasible = 0;
    double sink = 0;
    // Repeat until at least 0.2 s so that the clock resolution does not matter.
    int reps = 0;
    const auto t0 = Clock::now();
    do {
      for (const auto& p : ps) {
        const double mk = solver.makespan(p);
        if (reps == 0 && mk < 1e300) ++feasible;
        sink += mk < 1e300 ? mk : 0;
      }
      ++reps;
    } while (std::chrono::duration<double>(Clock::now() - t0).count() < 0.2);
    const double us =
        1e6 * std::chrono::duration<double>(Clock::now() - t0).count() / (reps * count);
    const auto t1 = Clock::now();
    for (const auto& p : ps) sink += solver.solve(p).makespan < 1e300 ? 1 : 0;
    const double us_s = 1e6 * std::chrono::duration<double>(Clock::now() - t1).count() / count;
    const double pairs = 4.0 * (ops + 1) * (ops + 1);
    std::printf("| %d | %.0f | %.1f %% | %d/%d | %.2f | %.2f |\n", ops, conflicts / count,
                100.0 * conflicts / count / pairs, feasible, count, us, us_s);
    std::fflush(stdout);
    if (sink == -1) std::printf("?");
  }

  std::printf("\nExact vs CBC MILP (same problems, optimum compared; MILP limit %.0f s each)\n\n",
              f.milp_time_limit);
  std::printf(
      "| ops per arm | problems | MILP optimal | same optimum | exact us | MILP ms (mean) | speed "
      "ratio |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (int ops : {9, 15, 25, 51}) {
    Rng rng(f.seed * 7 + static_cast<std::uint64_t>(ops));
    std::vector<TimedEventProblem> ps;
    for (int k = 0; k < f.milp_problems; ++k)
      ps.push_back(bench::random_cell_like_problem(rng, ops, f.threshold));
    const MilpComparison c = compare_with_milp(solver, ps, f.milp_problems, f.milp_time_limit);
    if (Termination::interrupted().should_stop()) return;
    std::printf("| %d | %d | %d | %d | %.2f | %.1f | %.0f |\n", ops, c.total, c.decided, c.same,
                1e6 * c.exact_s / c.total, 1e3 * c.milp_s / c.total, c.milp_s / c.exact_s);
    std::fflush(stdout);
  }
}

// The K-chain branch and bound on random cell-like problems of 3 and 4 chains (arms in a row):
// time per solve, nodes, how many it proves within 10 s, and how far the priority timing (its
// first incumbent) and the pairwise bound lie from the proven optimum.
void run_multi_chain(const TimingBenchOptions& f) {
  struct Row {
    int chains, ops;
    double threshold;
  };
  const int count = f.problems;
  std::printf(
      "K-chain branch and bound (one core, solver object reused, limit 10 s a solve), %d random "
      "cell-like problems per row\n\n",
      count);
  std::printf(
      "| chains x ops | threshold | conflicts (mean) | ms per solve (mean) | ms (max) | nodes "
      "(mean) | proven | priority above the optimum (mean, of those it timed) | pairwise bound "
      "below it (mean) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  MultiChainSolver solver;
  for (const Row row :
       {Row{3, 50, 1.7}, Row{3, 50, 1.5}, Row{3, 50, 1.3}, Row{4, 50, 1.5}, Row{3, 100, 1.5}}) {
    Rng rng(f.seed);
    double conflicts = 0, total_s = 0, max_s = 0, above = 0, below = 0, nodes = 0;
    int proven = 0, timed = 0;  // timed: proven and the priority timing found a timing
    for (int k = 0; k < count; ++k) {
      if (Termination::interrupted().should_stop()) return;
      const MultiChainProblem p =
          bench::random_cell_like_multi_chain(rng, row.chains, row.ops, row.threshold);
      for (const auto& pr : p.pairs())
        conflicts += static_cast<double>(pr.problem.conflicts().size());
      const auto t0 = Clock::now();
      const MultiChainSchedule s = solver.solve(p, Termination::after_seconds(10.0));
      const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
      total_s += dt;
      max_s = std::max(max_s, dt);
      nodes += static_cast<double>(solver.stats().nodes);
      if (s.status != SolveStatus::Optimal) continue;
      ++proven;
      if (std::isfinite(solver.stats().first_makespan)) {
        ++timed;
        above += solver.stats().first_makespan / s.makespan - 1.0;
      }
      below += 1.0 - solver.stats().lower_bound / s.makespan;
    }
    std::printf("| %d x %d | %.1f | %.0f | %.2f | %.1f | %.0f | %d/%d | %.2f %% (%d) | %.2f %% |\n",
                row.chains, row.ops, row.threshold, conflicts / count, 1e3 * total_s / count,
                1e3 * max_s, nodes / count, proven, count, timed ? 100.0 * above / timed : 0.0,
                timed, proven ? 100.0 * below / proven : 0.0);
    std::fflush(stdout);
  }
}

// The local search's timings (memetic.cpp, improve()): moves drawn from the plan as the search
// draws them (an arm, a move, the move's own draws), skipped when their busy-time bound exceeds
// the cutoff, the rest timed by the search's plan timer with its base at the plan and the cutoff
// --search-cutoff above the plan's makespan (a late-acceptance threshold a little above the
// current cost). With two arms the
// first 20 timed moves are also timed from scratch, without a cutoff, by a fresh solver: the two
// must agree (the optimum when it is within the cutoff, +infinity otherwise).
void run_search_timings(const TimingBenchOptions& f, const Instance& instance) {
  const PlanFile file = read_plan_file(instance, f.search_plan);
  const Plan& base = file.plan;
  const LoadedCell loaded = load_cell(instance, f.relation);
  const auto timer = make_plan_timer(instance, *loaded.conflicts);
  const auto tb = Clock::now();
  const double makespan = timer->makespan(base);
  const double base_ms = 1e3 * std::chrono::duration<double>(Clock::now() - tb).count();
  // Building the plan's problem from scratch (two arms: what a child or a start plan costs
  // before its timing), after the timing above has filled the relation's memo.
  double build_ms = 0.0;
  if (instance.num_arms() == 2) {
    const auto t = Clock::now();
    const TimedEventProblem q = timed_event_problem(instance, loaded.conflicts->two_arm(), base);
    build_ms = 1e3 * std::chrono::duration<double>(Clock::now() - t).count();
    if (q.n() < 0) std::printf("?");
  }
  if (!std::isfinite(makespan))
    throw std::invalid_argument(f.search_plan + ": the plan's sequences deadlock");
  timer->set_base(base);
  const double cutoff = makespan * (1.0 + f.search_cutoff);
  const auto moves = local_search_moves(instance);
  ArmTimes busy0(instance.num_arms());
  for (int a = 0; a < instance.num_arms(); ++a)
    busy0[static_cast<std::size_t>(a)] =
        timer->busy_time(a, base.tasks[static_cast<std::size_t>(a)]);
  Rng rng(f.seed);
  long drawn = 0, skipped = 0, timed = 0, within = 0, checked = 0, agree = 0;
  double seconds = 0.0;
  constexpr int kChecks = 20;
  Plan cand;
  for (int k = 0; k < f.problems; ++k) {
    if (Termination::interrupted().should_stop()) break;
    const int arm = rng.index(instance.num_arms());
    const LocalMove& move =
        *moves[static_cast<std::size_t>(rng.index(static_cast<int>(moves.size())))];
    MoveDraw d;
    if (!move.draw(base, arm, rng, d)) continue;
    ++drawn;
    ArmTimes busy = busy0;
    move.evaluate(base, d, busy);
    if (busy.max() > cutoff + 1e-9) {  // the search's --delta-margin
      ++skipped;
      continue;
    }
    cand = base;
    move.apply(cand, d);
    if (timer->relaxed(cand) > cutoff) {
      ++skipped;
      continue;
    }
    const auto t = Clock::now();
    const double ms = timer->makespan(cand, cutoff);
    seconds += std::chrono::duration<double>(Clock::now() - t).count();
    ++timed;
    if (std::isfinite(ms)) ++within;
    if (instance.num_arms() == 2 && checked < kChecks) {
      ++checked;
      const ConflictRelation& rel = loaded.conflicts->two_arm();
      const double fresh =
          solve_timed_event_exact(timed_event_problem(instance, rel, cand)).makespan;
      if (fresh <= cutoff ? ms == fresh : !std::isfinite(ms)) ++agree;
    }
  }
  std::printf(
      "\nLocal-search timings of %s on %s (one core; cutoff %.1f %% above its makespan)\n\n",
      f.search_plan.c_str(), f.instance.c_str(), 100.0 * f.search_cutoff);
  std::printf(
      "| arms, tasks | makespan | timing the plan (ms) | building its problem (ms) | moves drawn | "
      "skipped by the busy bound | "
      "timed | within the cutoff | ms per timing (mean) | timings per second | fresh timings "
      "agreeing |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::printf("| %d, %d | %.3f s | %.1f | %.1f | %ld | %ld | %ld | %ld | %.2f | %.1f | %ld/%ld |\n",
              instance.num_arms(), instance.num_tasks(), makespan, base_ms, build_ms, drawn,
              skipped, timed, within, timed ? 1e3 * seconds / static_cast<double>(timed) : 0.0,
              seconds > 0 ? static_cast<double>(timed) / seconds : 0.0, agree, checked);
  if (checked != agree)
    throw std::runtime_error("bench-timing: " + std::to_string(checked - agree) +
                             " incremental timings disagree with a fresh timing");
}

}  // namespace

void run_timing_bench(const TimingBenchOptions& f) {
  if (!f.search_plan.empty()) {
    if (f.instance.empty()) throw std::invalid_argument("--search-plan needs --instance");
    return run_search_timings(f, Instance::load(f.instance));
  }
  if (f.multi_chain) return run_multi_chain(f);
  if (!f.cell_only) run(f);
  if (f.instance.empty()) return;
  const Instance instance = Instance::load(f.instance);
  if (instance.num_arms() == 2)
    run_cell(f);
  else
    run_cell_k(f, instance);
}

}  // namespace duet::bench
