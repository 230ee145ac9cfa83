// duet bench-timing: time per solve of the exact coordination-diagram algorithm on random
// cell-like problems (moves alternating with zero-duration work, clustered conflicts), and its
// speed against the CBC MILP of the same problems (same optimum checked). Markdown tables.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/command.hpp"
#include "model/rng.hpp"
#include "solvers/core/termination.hpp"
#include "solvers/timing/coordination.hpp"
#include "solvers/timing/milp.hpp"
#include "solvers/timing/random_problem.hpp"

namespace duet::app {
namespace {

struct BenchFlags {
  int problems = 200;
  int milp_problems = 10;
  double milp_time_limit = 30.0;
  std::uint64_t seed = 1;
  double threshold = 1.5;
};

using Clock = std::chrono::steady_clock;

void run(const BenchFlags& f) {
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
      ps.push_back(random_cell_like_problem(rng, ops, f.threshold));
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
    int optimal = 0, same = 0, total = 0;
    double exact_s = 0, milp_s = 0;
    for (int k = 0; k < f.milp_problems; ++k) {
      if (Termination::interrupted().should_stop()) return;
      const auto p = random_cell_like_problem(rng, ops, f.threshold);
      const auto t0 = Clock::now();
      TimedEventSchedule e;
      int reps = 0;
      do {
        e = solver.solve(p);
        ++reps;
      } while (std::chrono::duration<double>(Clock::now() - t0).count() < 0.01);
      exact_s += std::chrono::duration<double>(Clock::now() - t0).count() / reps;
      TimingMilpOptions o;
      o.time_limit = f.milp_time_limit;
      const auto t1 = Clock::now();
      const auto mi = solve_timed_event_milp(p, o);
      milp_s += std::chrono::duration<double>(Clock::now() - t1).count();
      ++total;
      if (mi.status == SolveStatus::Optimal || mi.status == SolveStatus::Infeasible) ++optimal;
      const bool agree =
          (mi.status == SolveStatus::Infeasible && e.status == SolveStatus::Infeasible) ||
          (mi.status == SolveStatus::Optimal && e.status == SolveStatus::Optimal &&
           std::abs(mi.makespan - e.makespan) <= 1e-6 * std::max(1.0, e.makespan));
      if (agree) ++same;
    }
    std::printf("| %d | %d | %d | %d | %.2f | %.1f | %.0f |\n", ops, total, optimal, same,
                1e6 * exact_s / total, 1e3 * milp_s / total, milp_s / exact_s);
    std::fflush(stdout);
  }
}

const CommandRegistrar reg{
    90, [](CLI::App& app) {
      auto f = std::make_shared<BenchFlags>();
      auto* sub =
          app.add_subcommand("bench-timing", "exact timing solver speed, and against the CBC MILP");
      sub->add_option("--problems", f->problems, "random problems per size")->capture_default_str();
      sub->add_option("--milp-problems", f->milp_problems,
                      "problems per size for the MILP comparison")
          ->capture_default_str();
      sub->add_option("--milp-time-limit", f->milp_time_limit, "seconds per MILP")
          ->capture_default_str();
      sub->add_option("--threshold", f->threshold, "conflict depth threshold (lower: denser)")
          ->capture_default_str();
      sub->add_option("--seed", f->seed, "random seed")->capture_default_str();
      sub->callback([f] { run(*f); });
    }};

}  // namespace
}  // namespace duet::app
