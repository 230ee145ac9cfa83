#include "solvers/bounds/bounds.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <functional>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/hash.hpp"

#include "solvers/bounds/branch_and_cut.hpp"
#include "solvers/bounds/heuristic.hpp"
#include "solvers/bounds/lagrangian.hpp"
#include "solvers/bounds/lower_bounds.hpp"
#include "solvers/bounds/route_bound.hpp"

namespace duet {
namespace {

struct HeuristicRun {
  HeuristicResult result;
  double found_at = 0.0;  // seconds since the bound's start when its best tours were found
};

// The heuristic's `options.heuristic_runs` runs, `threads` at a time, each stopped by its
// iteration count (deterministic) or `stop`; a run after the first is skipped once `stop` has
// fired. `elapsed` gives the seconds since the bound's start. In run order.
std::vector<std::optional<HeuristicRun>> heuristic_runs(const RoutingProblem& p,
                                                        const BoundOptions& options, double target,
                                                        const Termination& stop,
                                                        const std::function<double()>& elapsed) {
  const int runs = std::max(1, options.heuristic_runs);
  std::vector<std::optional<HeuristicRun>> results(static_cast<std::size_t>(runs));
  auto run_one = [&](int run) {
    if (run > 0 && stop.should_stop()) return;
    HeuristicOptions ho;
    ho.seed = derive_seed(options.seed, "run " + std::to_string(run));
    ho.iterations = options.heuristic_iterations;
    ho.target = target;
    const double run_start = elapsed();
    HeuristicResult h = solve_heuristic(p, ho, stop);
    const double at = run_start + h.seconds_to_best;
    results[static_cast<std::size_t>(run)] = HeuristicRun{std::move(h), at};
  };
  const int threads = std::clamp(options.threads, 1, runs);
  if (threads == 1) {
    for (int run = 0; run < runs; ++run) run_one(run);
    return results;
  }
  // An exception in a thread (out of memory, say) is passed on, as the serial path would.
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(threads));
  std::vector<std::thread> pool;
  try {
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&, t] {
        try {
          for (int run = t; run < runs; run += threads) run_one(run);
        } catch (...) {
          errors[static_cast<std::size_t>(t)] = std::current_exception();
        }
      });
  } catch (...) {  // a thread could not be started: the others finish first
    for (auto& th : pool) th.join();
    throw;
  }
  for (auto& th : pool) th.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  return results;
}

}  // namespace

BoundReport compute_bounds(const RoutingProblem& p, const BoundOptions& options,
                           const Termination& stop) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  // `stop` may carry a sooner deadline of its own (a command's limit counted from its start).
  const Termination deadline = Termination::after_seconds(options.time_limit) || stop;
  const double budget = std::min(options.time_limit, deadline.remaining_seconds());
  BoundReport rep;

  // Upper bound. Each heuristic run stops by its iteration count (deterministic); a guard at
  // 40 % of the budget keeps them from eating branch and cut's time. Runs go `threads` at a
  // time; the best makespan wins, ties to the lower run, so the result does not depend on
  // the number of threads (unless the guard fires: then which runs started depends on timing).
  const Termination heuristic_stop = Termination::after_seconds(0.4 * budget) || stop;
  // The round trip bound first (one O(K n^2) pass): the heuristic stops if it meets it.
  const auto round_trip_start = Clock::now();
  const double round_trip = round_trip_bound(p);
  // The LP's formulation makes a few such passes, its first allocations not interruptible, so
  // without about five passes' time left it could only overrun the limit.
  const double pass = std::chrono::duration<double>(Clock::now() - round_trip_start).count();
  bool have = false;
  for (const auto& run : heuristic_runs(p, options, round_trip, heuristic_stop, elapsed)) {
    if (!run || (have && !(run->result.evaluation.makespan < rep.upper_bound))) continue;
    have = true;
    rep.upper_bound = run->result.evaluation.makespan;
    rep.tours = run->result.solution;
    rep.evaluation = run->result.evaluation;
    rep.upper_method = "heuristic";
    rep.upper_seconds = run->found_at;
  }

  auto offer = [&](const std::string& method, double value) {
    rep.lower_bounds.push_back({method, value, elapsed()});
    if (rep.lower_method.empty() || value > rep.lower_bound) {
      rep.lower_bound = value;
      rep.lower_method = method;
      rep.lower_seconds = rep.lower_bounds.back().seconds;
    }
  };
  offer("round_trip", round_trip);
  // The first bound offered, proven before the heuristic ran.
  rep.lower_seconds = rep.lower_bounds.back().seconds = pass;
  // The Lagrangian bound costs O(n^2) per iteration and no LP: at most 15 % of what is left.
  if (!deadline.should_stop()) {
    double sum_upper = 0.0;
    for (double t : rep.evaluation.vehicle_times) sum_upper += t;
    const Termination lagrangian_stop =
        Termination::after_seconds(0.15 * deadline.remaining_seconds()) || deadline;
    offer("lagrangian", lagrangian_bound(p, sum_upper, {}, lagrangian_stop).bound);
  }
  // The dedicated tasks' LPs: at most a quarter of what is left (on a 1 000-task cell they took
  // all of a 30 s budget before the Lagrangian bound had its turn).
  if (!deadline.should_stop())
    offer("dedicated_tasks",
          dedicated_tasks_bound(
              p, Termination::after_seconds(0.25 * deadline.remaining_seconds()) || deadline));
  if (rep.lower_bound < rep.upper_bound * (1 - 1e-9) && !deadline.should_stop() &&
      deadline.remaining_seconds() >= 5.0 * pass) {
    const LpBoundResult lp = lp_bound(p, rep.upper_bound * (1 + 1e-9) + 1e-9, {}, deadline);
    offer("lp_gsec", lp.bound);
  }

  // The route bound: whole routes, not the vehicles' average load (which is all the two-index
  // LP sees), so it is what bounds three or more vehicles.
  if (options.route_share > 0.0 && (p.num_vehicles() >= 3 || options.route_two) &&
      p.num_tasks() <= options.route_tasks_per_vehicle * p.num_vehicles() &&
      rep.lower_bound < rep.upper_bound * (1 - 1e-9) && !deadline.should_stop()) {
    // Most of a short run (branch and cut stalls at its root beyond two vehicles), less of a
    // long one (where branch and cut goes on to close rows the route bound cannot).
    const double left = deadline.remaining_seconds();
    const Termination route_stop = Termination::after_seconds(std::min(
                                       options.route_share * left, std::max(20.0, 0.3 * left))) ||
                                   deadline;
    const RouteBoundResult rb =
        route_bound(p, rep.lower_bound, rep.upper_bound, rep.tours, {}, route_stop);
    if (rb.proofs > 0) offer("route", rb.bound);
    rep.route = rb;
  }

  // Nothing left to prove when a bound already meets the tours (e.g. the round trip).
  const bool closed = rep.lower_bound >= rep.upper_bound * (1 - 1e-9);
  bool bc_proven = false;
  if (options.branch_and_cut && !closed && !deadline.should_stop() &&
      deadline.remaining_seconds() >= 5.0 * pass) {
    BranchCutOptions bo;
    bo.time_limit =
        std::max(0.01, std::min(options.time_limit - elapsed(), deadline.remaining_seconds()));
    const double bc_start = elapsed();
    const BranchCutResult bc = branch_and_cut(p, rep.tours, bo, deadline);
    offer("branch_and_cut", bc.lower_bound);
    rep.bc_nodes = bc.nodes;
    bc_proven = bc.status == SolveStatus::Optimal;
    if (bc.solution && bc.upper_bound < rep.upper_bound) {
      rep.tours = *bc.solution;
      rep.evaluation = evaluate(p, rep.tours);
      rep.upper_bound = rep.evaluation.makespan;
      rep.upper_method = "branch_and_cut";
      rep.upper_seconds = bc_start + std::max(0.0, bc.solution_seconds);
    }
  }
  // A lower bound can never usefully exceed a feasible value; clamp rounding residue.
  rep.lower_bound = std::min(rep.lower_bound, rep.upper_bound);
  rep.gap = rep.upper_bound > 0 ? (rep.upper_bound - rep.lower_bound) / rep.upper_bound : 0.0;
  // Not proven: stopped by the deadline or a signal (whichever fired), or, without branch and
  // cut, done.
  if (bc_proven || rep.gap <= 1e-5)
    rep.status = SolveStatus::Optimal;
  else
    rep.status = deadline.status_if_stopped(options.branch_and_cut ? SolveStatus::TimeLimit
                                                                   : SolveStatus::Feasible);
  rep.seconds = elapsed();
  return rep;
}

}  // namespace duet
