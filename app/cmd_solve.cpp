// duet solve INSTANCE --method memetic|sync-ga|paper|exact|relaxation: plan, time, verify, write
// the plan file.
#include <chrono>
#include <iostream>
#include <stdexcept>

#include "app/command.hpp"
#include "app/pipeline.hpp"
#include "model/relaxation.hpp"
#include "solvers/bounds/bounds.hpp"
#include "solvers/paper/paper_heuristic.hpp"
#include "solvers/search/memetic.hpp"
#include "solvers/search/seeding.hpp"
#include "solvers/timing/coordination.hpp"

namespace duet::app {
namespace {

struct SolveFlags {
  std::string instance;
  std::string method = "memetic";
  long children = 1000000000;
  double bound_time = 10.0;
  std::string out;
  int plans = 80;
  bool json = false;
  GaFlags ga;
  RelationFlags relation;
};

void run(const SolveFlags& f) {
  const auto start = std::chrono::steady_clock::now();  // the limit counts from here
  const Instance instance = Instance::load(f.instance);
  const LoadedRelation loaded = load_relation(instance, f.relation);
  const ConflictRelation& rel = *loaded.relation;
  const SyncEvaluator eval(instance, rel);
  const bool many = f.method != "sync-ga";  // the heuristic and exact timing look at N plans
  const bool memetic = f.method == "memetic";
  const bool uses_ga = f.method != "relaxation";
  // The time limit covers the whole solve. For the memetic search (default limit 60 s, none when
  // only --children is given, so that the run is deterministic) the GA start may use 10 % of
  // it, the relaxation's start plans 50 % and the bound 10 %; the search gets what is left.
  const bool children_only = f.children < SolveFlags{}.children;
  const double limit =
      memetic && !children_only && !(f.ga.time_limit < std::numeric_limits<double>::infinity())
          ? 60.0
          : f.ga.time_limit;
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  SyncGaResult ga;
  if (uses_ga) {
    ga = run_sync_ga(eval, ga_options(f.ga, many ? f.plans : 1),
                     termination((memetic ? 0.1 : 1.0) * limit - elapsed()),
                     f.ga.quiet ? nullptr : &std::cerr);
    if (ga.best.empty())
      throw NoSolution(std::string("no conflict-free synchronized plan found (") +
                       std::string(to_string(ga.status)) + ")");
  }
  nlohmann::json meta = {
      {"method", f.method}, {"seed", f.ga.seed}, {"settings", ga_settings(f.ga)}};
  if (uses_ga) meta["status"] = to_string(ga.status);
  PlanFile file;
  nlohmann::json extra = nlohmann::json::object();  // wall-clock facts: on stdout only, so plan
                                                    // files stay reproducible
  if (f.method == "sync-ga") {
    file = verified_plan(instance, rel, plan_of(instance, ga.best[0]),
                         sync_schedule(eval, ga.best[0]), "sync", meta);
  } else if (f.method == "paper") {
    // STEP 5-6: the heuristic on each of the N best GA plans; keep the smallest END.
    std::size_t best = 0;
    PaperResult best_result;
    for (std::size_t i = 0; i < ga.best.size(); ++i) {
      PaperResult r = paper_heuristic(eval, ga.best[i]);
      if (i == 0 || r.timing.end < best_result.timing.end) {
        best = i;
        best_result = std::move(r);
      }
    }
    meta["ga_rank"] = best + 1;
    meta["ga_makespan"] = ga.makespans[best];
    meta["desynchronized_steps"] = best_result.timing.desynchronized();
    file = verified_plan(instance, rel, plan_of(instance, ga.best[best]), best_result.schedule,
                         "paper-async", meta);
  } else if (memetic) {
    // A proven lower bound of the relaxation, for the gap and an early stop.
    BoundOptions bopt;
    bopt.time_limit = std::max(0.1, std::min(f.bound_time, 0.1 * limit));
    bopt.seed = f.ga.seed;
    bopt.branch_and_cut = false;
    // (The relaxation models closed tours only: open-path cells get no bound, lb = 0.)
    const double lb =
        instance.return_home()
            ? compute_bounds(relaxation_of(instance), bopt, Termination::interrupted()).lower_bound
            : 0.0;
    // Start plans: the relaxation's and the GA's.
    RelaxationSeedOptions so;
    so.seed = f.ga.seed;
    std::vector<Plan> initial = relaxation_plans(instance, so, termination(0.5 * limit));
    for (const SyncPlan& sp : ga.best) initial.push_back(plan_of(instance, sp));
    ExactPlanTimer timer(instance, rel);
    MemeticOptions mo;
    mo.seed = f.ga.seed;
    mo.generations = f.children;
    mo.lower_bound = lb;
    const MemeticResult r =
        run_memetic(timer, initial, mo, termination(std::max(0.0, limit - elapsed())),
                    f.ga.quiet ? nullptr : &std::cerr);
    const TimedEventSchedule s = timer.schedule(r.best);
    meta["status"] = to_string(r.status);
    meta["children"] = r.generations;
    meta["timings"] = r.evaluations;
    meta["settings"]["children"] = f.children;
    meta["settings"]["time_limit"] = limit;
    extra["history"] = r.history;
    extra["seconds_to_best"] = r.seconds_to_best;
    // The bound comes from a time-limited LP: it may differ between runs, the plan does not.
    extra["lower_bound"] = lb > 0 ? nlohmann::json(lb) : nlohmann::json(nullptr);
    extra["gap"] = lb > 0 ? nlohmann::json((r.makespan - lb) / lb) : nlohmann::json(nullptr);
    extra["status"] = to_string(r.status);
    file = verified_plan(instance, rel, r.best,
                         schedule_from_starts(instance, r.best, s.start_a, s.start_b),
                         "exact-async", meta);
    if (!f.ga.quiet)
      std::cerr << "memetic: " << r.generations << " children, " << r.evaluations
                << " exact timings (" << r.skipped << " moves pruned by the bound) in " << r.seconds
                << " s; best found after " << r.seconds_to_best << " s\n";
  } else if (f.method == "relaxation") {
    // The baseline the memetic search starts from: the relaxation's tours, timed exactly.
    if (!instance.return_home())
      throw std::invalid_argument(
          "return_home: --method relaxation needs closed tours (return_home true)");
    RelaxationSeedOptions so;
    so.seed = f.ga.seed;
    ExactPlanTimer timer(instance, rel);
    Plan best;
    double best_ms = std::numeric_limits<double>::infinity();
    for (const Plan& p : relaxation_plans(instance, so, termination(limit - elapsed()))) {
      const double ms = timer.makespan(p);
      if (ms < best_ms) best_ms = ms, best = p;
    }
    if (!(best_ms < std::numeric_limits<double>::infinity()))
      throw NoSolution("every pair of relaxation tours deadlocks");
    const TimedEventSchedule s = timer.schedule(best);
    file = verified_plan(instance, rel, best,
                         schedule_from_starts(instance, best, s.start_a, s.start_b), "exact-async",
                         meta);
  } else {  // exact: the optimal timing of each of the N best GA plans' sequences
    CoordinationSolver solver;
    std::size_t best = 0;
    TimedEventSchedule best_timing;
    for (std::size_t i = 0; i < ga.best.size(); ++i) {
      const TimedEventSchedule s =
          solver.solve(timed_event_problem(instance, rel, plan_of(instance, ga.best[i])));
      if (s.status == SolveStatus::Optimal && s.makespan < best_timing.makespan) {
        best = i;
        best_timing = s;
      }
    }
    // Sync plans always have a collision-free timing, so some plan was timed.
    const Plan plan = plan_of(instance, ga.best[best]);
    meta["ga_rank"] = best + 1;
    meta["ga_makespan"] = ga.makespans[best];
    file = verified_plan(
        instance, rel, plan,
        schedule_from_starts(instance, plan, best_timing.start_a, best_timing.start_b),
        "exact-async", meta);
  }
  if (!f.out.empty()) write_plan(instance, file, f.out);
  if (!f.ga.quiet && uses_ga)
    std::cerr << "sync-ga: " << ga.generations << " generations, " << ga.evaluations
              << " evaluations in " << ga.seconds << " s ("
              << static_cast<long>(static_cast<double>(ga.evaluations) / std::max(1e-9, ga.seconds))
              << "/s)\n";
  if (f.json) {
    nlohmann::json summary = {{"method", f.method},
                              {"timing", file.timing},
                              {"makespan", file.schedule.makespan},
                              {"out", f.out}};
    if (uses_ga) {
      summary["status"] = to_string(ga.status);
      summary["ga_best"] = ga.makespans[0];
      summary["plans"] = ga.best.size();
    }
    summary.update(extra);
    print_json(summary);
  } else {
    std::cout << f.method << ": makespan " << file.schedule.makespan << " s (" << file.timing;
    if (uses_ga) std::cout << "; best GA plan " << ga.makespans[0] << " s";
    std::cout << ")" << (f.out.empty() ? "" : ", written to " + f.out) << "\n";
  }
}

const CommandRegistrar reg{
    30, [](CLI::App& app) {
      auto f = std::make_shared<SolveFlags>();
      auto* sub = app.add_subcommand("solve", "plan both arms and write a verified plan file");
      sub->add_option("instance", f->instance, "instance JSON file")->required();
      sub->add_option("--method", f->method,
                      "sync-ga: the synchronized GA; paper: GA then the partially asynchronous "
                      "heuristic on the N best "
                      "plans; exact: GA then the optimal timing of the N best plans' sequences; "
                      "relaxation: the collision-free relaxation's tours, timed exactly; "
                      "memetic: search on the exact makespan from both")
          ->check(CLI::IsMember({"memetic", "sync-ga", "paper", "exact", "relaxation"}))
          ->capture_default_str();
      sub->add_option("--plans", f->plans,
                      "N: GA plans handed to the heuristic or the exact timing")
          ->check(CLI::Range(1, 100000))
          ->capture_default_str();
      sub->add_option("--out", f->out, "plan file to write");
      sub->add_option("--children", f->children,
                      "memetic: limit on children (deterministic with a seed)")
          ->check(CLI::PositiveNumber);
      sub->add_option("--bound-time", f->bound_time,
                      "memetic: seconds for the relaxation's lower bound")
          ->check(CLI::PositiveNumber)
          ->capture_default_str();
      sub->add_flag("--json", f->json, "machine-readable summary on stdout");
      add_ga_flags(sub, f->ga);
      add_relation_flags(sub, f->relation);
      sub->callback([f] { run(*f); });
    }};

}  // namespace
}  // namespace duet::app
