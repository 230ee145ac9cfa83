// duet solve INSTANCE --method sync-ga|paper|exact: plan, time, verify, write the plan file.
#include <iostream>

#include "app/command.hpp"
#include "app/pipeline.hpp"
#include "solvers/paper/paper_heuristic.hpp"
#include "solvers/timing/coordination.hpp"

namespace duet::app {
namespace {

struct SolveFlags {
  std::string instance;
  std::string method = "paper";
  std::string out;
  int plans = 80;
  bool json = false;
  GaFlags ga;
  RelationFlags relation;
};

void run(const SolveFlags& f) {
  const Instance instance = Instance::load(f.instance);
  const LoadedRelation loaded = load_relation(instance, f.relation);
  const ConflictRelation& rel = *loaded.relation;
  const SyncEvaluator eval(instance, rel);
  const bool many = f.method != "sync-ga";  // the heuristic and exact timing look at N plans
  const SyncGaResult ga =
      run_sync_ga(eval, ga_options(f.ga, many ? f.plans : 1), termination(f.ga.time_limit),
                  f.ga.quiet ? nullptr : &std::cerr);
  if (ga.best.empty())
    throw NoSolution(std::string("no conflict-free synchronized plan found (") +
                     std::string(to_string(ga.status)) + ")");
  nlohmann::json meta = {
      {"method", f.method}, {"seed", f.ga.seed}, {"settings", ga_settings(f.ga)}};
  meta["status"] = to_string(ga.status);
  PlanFile file;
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
  } else {  // exact: the optimal timing of each of the N best GA plans' sequences
    CoordinationSolver solver;
    double best_makespan = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < ga.best.size(); ++i) {
      const Plan plan = plan_of(instance, ga.best[i]);
      const TimedEventSchedule s = solver.solve(timed_event_problem(instance, rel, plan));
      if (s.status != SolveStatus::Optimal || !(s.makespan < best_makespan)) continue;
      best_makespan = s.makespan;
      meta["ga_rank"] = i + 1;
      meta["ga_makespan"] = ga.makespans[i];
      file = verified_plan(instance, rel, plan,
                           schedule_from_starts(instance, plan, s.start_a, s.start_b),
                           "exact-async", meta);
    }
  }
  if (!f.out.empty()) write_plan(instance, file, f.out);
  if (!f.ga.quiet)
    std::cerr << "sync-ga: " << ga.generations << " generations, " << ga.evaluations
              << " evaluations in " << ga.seconds << " s ("
              << static_cast<long>(static_cast<double>(ga.evaluations) / std::max(1e-9, ga.seconds))
              << "/s)\n";
  if (f.json) {
    print_json({{"method", f.method},
                {"timing", file.timing},
                {"makespan", file.schedule.makespan},
                {"status", to_string(ga.status)},
                {"ga_best", ga.makespans[0]},
                {"plans", ga.best.size()},
                {"out", f.out}});
  } else {
    std::cout << f.method << ": makespan " << file.schedule.makespan << " s (" << file.timing
              << "; best GA plan " << ga.makespans[0] << " s)"
              << (f.out.empty() ? "" : ", written to " + f.out) << "\n";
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
                      "plans; exact: GA then the optimal timing of the N best plans' sequences")
          ->check(CLI::IsMember({"sync-ga", "paper", "exact"}))
          ->capture_default_str();
      sub->add_option("--plans", f->plans,
                      "N: GA plans handed to the heuristic or the exact timing")
          ->check(CLI::Range(1, 100000))
          ->capture_default_str();
      sub->add_option("--out", f->out, "plan file to write");
      sub->add_flag("--json", f->json, "machine-readable summary on stdout");
      add_ga_flags(sub, f->ga);
      add_relation_flags(sub, f->relation);
      sub->callback([f] { run(*f); });
    }};

}  // namespace
}  // namespace duet::app
