// duet reproduce INSTANCE --plans 80 --seed S: the seed paper's Tables 3 and 4 (GA total,
// heuristic total, difference), with duet's exact timing of the same plans beside them,
// the relaxation's heuristic "ideal" value and its proven lower bound.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <numeric>
#include <sstream>

#include "app/command.hpp"
#include "app/pipeline.hpp"
#include "app/plot/figures.hpp"
#include "model/relaxation.hpp"
#include "solvers/bounds/bounds.hpp"
#include "solvers/paper/paper_heuristic.hpp"
#include "solvers/search/memetic.hpp"
#include "solvers/search/seeding.hpp"
#include "solvers/timing/coordination.hpp"

namespace duet::app {
namespace {

struct ReproduceFlags {
  std::string instance;
  int plans = 80;
  std::string out_dir;
  double bound_time = 30.0;
  double memetic_time = 60.0;
  GaFlags ga;
  RelationFlags relation;
};

struct Row {
  int rank = 0;  // 1-based GA rank
  double sync = 0.0;
  double paper = 0.0;
  double exact = 0.0;
  int desync = 0;
  int steps = 0;
  bool exceptional = false;
};

std::string fmt(double v, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string table(const std::vector<Row>& rows, const std::string& title, double lb) {
  std::ostringstream os;
  os << "### " << title
     << "\n\n| GA rank | GA total (s) | heuristic (s) | difference (s) | exact (s) | desync. steps "
        "| gap of exact to LB |\n"
     << "| ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const Row& r : rows)
    os << "| " << r.rank << " | " << fmt(r.sync) << " | " << fmt(r.paper) << " | "
       << fmt(r.sync - r.paper) << " | " << fmt(r.exact) << " | " << r.desync << "/" << r.steps
       << " | " << (lb > 0 ? fmt(100.0 * (r.exact - lb) / lb, 1) + " %" : "-") << " |\n";
  return os.str() + "\n";
}

void run(const ReproduceFlags& f) {
  const auto t0 = std::chrono::steady_clock::now();
  const Instance instance = Instance::load(f.instance);
  const LoadedRelation loaded = load_relation(instance, f.relation);
  const ConflictRelation& rel = *loaded.relation;
  const SyncEvaluator eval(instance, rel);
  const SyncGaResult ga = run_sync_ga(eval, ga_options(f.ga, f.plans), termination(f.ga.time_limit),
                                      f.ga.quiet ? nullptr : &std::cerr);
  if (ga.best.empty()) throw NoSolution("no conflict-free synchronized plan found");

  const std::string dir = f.out_dir.empty() ? "out/" + instance.name() : f.out_dir;
  std::filesystem::create_directories(dir);
  CoordinationSolver exact;
  std::vector<Row> rows;
  int exceptional_plans = 0;
  std::size_t best_paper = 0, best_exact = 0;
  std::vector<PaperResult> paper(ga.best.size());
  std::vector<TimedEventSchedule> timed(ga.best.size());
  for (std::size_t i = 0; i < ga.best.size(); ++i) {
    const Plan plan = plan_of(instance, ga.best[i]);
    paper[i] = paper_heuristic(eval, ga.best[i]);
    timed[i] = exact.solve(timed_event_problem(instance, rel, plan));
    if (timed[i].status != SolveStatus::Optimal)
      throw std::logic_error("internal error: a GA plan has no exact timing");
    // Every schedule in the table passes the verifier.
    verified_plan(instance, rel, plan, sync_schedule(eval, ga.best[i]), "sync", {});
    verified_plan(instance, rel, plan, paper[i].schedule, "paper-async", {});
    verified_plan(instance, rel, plan,
                  schedule_from_starts(instance, plan, timed[i].start_a, timed[i].start_b),
                  "exact-async", {});
    Row r{static_cast<int>(i + 1),
          ga.makespans[i],
          paper[i].timing.end,
          timed[i].makespan,
          paper[i].timing.desynchronized(),
          ga.best[i].size(),
          paper[i].timing.exceptional > 0};
    exceptional_plans += r.exceptional;
    rows.push_back(r);
    if (r.paper < rows[best_paper].paper) best_paper = i;
    if (r.exact < rows[best_exact].exact) best_exact = i;
  }

  // The collision-free relaxation: the heuristic value the paper calls "ideal", and a
  // proven lower bound (every plan's makespan is at least this).
  const RoutingProblem relax = relaxation_of(instance);
  BoundOptions bopt;
  bopt.time_limit = f.bound_time;
  bopt.seed = f.ga.seed;
  const BoundReport bound = compute_bounds(relax, bopt, Termination::interrupted());
  const double lb = bound.lower_bound;

  // duet's own search on the exact objective, started from the relaxation's tours and all the
  // GA plans.
  RelaxationSeedOptions so;
  so.seed = f.ga.seed;
  std::vector<Plan> initial = relaxation_plans(instance, so, Termination::interrupted());
  ExactPlanTimer timer(instance, rel);
  // What the "ideal" tours give once collisions count: the best of them, exactly timed.
  double tours_exact = std::numeric_limits<double>::infinity();
  for (const Plan& p : initial) tours_exact = std::min(tours_exact, timer.makespan(p));
  for (const SyncPlan& sp : ga.best) initial.push_back(plan_of(instance, sp));
  MemeticOptions mo;
  mo.seed = f.ga.seed;
  mo.lower_bound = lb;
  const MemeticResult mem = run_memetic(timer, initial, mo, termination(f.memetic_time), nullptr);
  const TimedEventSchedule mem_timing = timer.schedule(mem.best);
  const Schedule mem_schedule =
      schedule_from_starts(instance, mem.best, mem_timing.start_a, mem_timing.start_b);

  nlohmann::json meta = {
      {"method", "reproduce"}, {"seed", f.ga.seed}, {"settings", ga_settings(f.ga)}};
  auto with_rank = [&](std::size_t i) {
    nlohmann::json m = meta;
    m["ga_rank"] = i + 1;
    return m;
  };
  write_plan(instance,
             verified_plan(instance, rel, plan_of(instance, ga.best[0]),
                           sync_schedule(eval, ga.best[0]), "sync", with_rank(0)),
             dir + "/best_sync.json");
  write_plan(instance,
             verified_plan(instance, rel, plan_of(instance, ga.best[best_paper]),
                           paper[best_paper].schedule, "paper-async", with_rank(best_paper)),
             dir + "/best_paper.json");
  {
    const Plan plan = plan_of(instance, ga.best[best_exact]);
    write_plan(instance,
               verified_plan(instance, rel, plan,
                             schedule_from_starts(instance, plan, timed[best_exact].start_a,
                                                  timed[best_exact].start_b),
                             "exact-async", with_rank(best_exact)),
               dir + "/best_exact.json");
  }

  {
    nlohmann::json m = meta;
    m["method"] = "memetic";
    m["lower_bound"] = lb;
    m["settings"]["time_limit"] = f.memetic_time;
    const PlanFile best_mem =
        verified_plan(instance, rel, mem.best, mem_schedule, "exact-async", m);
    write_plan(instance, best_mem, dir + "/best_memetic.json");
    // Figures: the best heuristic plan and the memetic plan (cell, paths, Gantt), and the
    // memetic plan's coordination diagram.
    const Plan paper_plan = plan_of(instance, ga.best[best_paper]);
    write_file_atomic(dir + "/best_paper.svg",
                      plot::stack_figures({plot::cell_svg(instance, &paper_plan),
                                           plot::gantt_svg(instance, paper[best_paper].schedule)}));
    write_file_atomic(dir + "/best_memetic.svg",
                      plot::stack_figures({plot::cell_svg(instance, &mem.best),
                                           plot::gantt_svg(instance, mem_schedule)}));
    write_file_atomic(
        dir + "/best_memetic_coordination.svg",
        plot::coordination_figure(timed_event_problem(instance, rel, mem.best), &mem_timing));
  }
  std::vector<Row> by_paper = rows;
  std::stable_sort(by_paper.begin(), by_paper.end(),
                   [](const Row& a, const Row& b) { return a.paper < b.paper; });
  const Row& r1 = rows[0];
  const Row& rp = rows[best_paper];
  const Row& rx = rows[best_exact];
  double red_min = 1e300, red_max = 0.0, gain_sum = 0.0;
  for (const Row& r : rows) {
    red_min = std::min(red_min, r.sync - r.paper);
    red_max = std::max(red_max, r.sync - r.paper);
    gain_sum += r.paper - r.exact;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::ostringstream md;
  md << "# Reproduction of Chung and Hwang (2020) on " << instance.name() << "\n\n"
     << "Command: `duet reproduce " << f.instance << " --plans " << f.plans << " --seed "
     << f.ga.seed << " --generations " << f.ga.generations << "` (" << fmt(seconds, 1) << " s; GA "
     << ga.generations << " generations, " << ga.evaluations << " fitness evaluations, "
     << static_cast<long>(static_cast<double>(ga.evaluations) / std::max(1e-9, ga.seconds))
     << "/s).\n\n"
     << "| quantity | value |\n| --- | --- |\n"
     << "| plans (distinct, feasible) | " << rows.size() << " |\n"
     << "| best synchronized GA plan | " << fmt(r1.sync) << " s |\n"
     << "| heuristic on it (GA rank 1) | " << fmt(r1.paper) << " s ("
     << fmt(100.0 * (r1.paper - r1.sync) / r1.sync, 1) << " %) |\n"
     << "| best heuristic result | " << fmt(rp.paper) << " s, from GA rank " << rp.rank << " (GA "
     << fmt(rp.sync) << " s); " << fmt(100.0 * (rp.paper - r1.sync) / r1.sync, 1)
     << " % vs the best GA plan |\n"
     << "| its desynchronized steps | " << rp.desync << " of " << rp.steps << " |\n"
     << "| heuristic reductions over all plans | " << fmt(red_min) << " to " << fmt(red_max)
     << " s |\n"
     << "| plans meeting the exceptional case (8) | " << exceptional_plans << " of " << rows.size()
     << " |\n"
     << "| best exact timing of the same plans | " << fmt(rx.exact) << " s, from GA rank "
     << rx.rank << "; mean gain over the heuristic "
     << fmt(gain_sum / static_cast<double>(rows.size())) << " s |\n"
     << "| memetic search on the exact makespan (" << fmt(f.memetic_time, 0)
     << " s, from the relaxation's tours and all GA plans) | " << fmt(mem.makespan) << " s ("
     << fmt(100.0 * (mem.makespan - r1.sync) / r1.sync, 1)
     << " % vs the best GA plan; gap to the bound " << fmt(100.0 * (mem.makespan - lb) / lb, 2)
     << " %; " << mem.evaluations << " exact timings) |\n"
     << "| \"ideal\" (heuristic value of the collision-free relaxation, not a bound) | "
     << fmt(bound.upper_bound) << " s (" << fmt(100.0 * (bound.upper_bound - r1.sync) / r1.sync, 1)
     << " % vs the best GA plan) |\n"
     << "| the relaxation's tours (" << so.runs << " heuristic runs), exactly timed | "
     << (std::isfinite(tours_exact) ? fmt(tours_exact) + " s" : std::string("all deadlock"))
     << " |\n"
     << "| proven lower bound of the relaxation | " << fmt(lb) << " s (" << bound.lower_method
     << ", " << to_string(bound.status) << ", gap " << fmt(100.0 * bound.gap, 2) << " %) |\n\n"
     << table(rows, "Table 3: by GA rank", lb)
     << table(by_paper, "Table 4: by heuristic result", lb);
  write_file_atomic(dir + "/reproduce.md", md.str());
  std::ostringstream csv;
  csv << "ga_rank,ga_total_s,heuristic_s,difference_s,exact_s,desynchronized_steps,steps,"
         "exceptional\n";
  for (const Row& r : rows)
    csv << r.rank << "," << fmt(r.sync, 6) << "," << fmt(r.paper, 6) << ","
        << fmt(r.sync - r.paper, 6) << "," << fmt(r.exact, 6) << "," << r.desync << "," << r.steps
        << "," << r.exceptional << "\n";
  write_file_atomic(dir + "/reproduce.csv", csv.str());
  std::cout << md.str().substr(0, md.str().find("### Table 3"))
            << "Tables, CSV and plans written to " << dir << "/\n";
}

const CommandRegistrar reg{
    45, [](CLI::App& app) {
      auto f = std::make_shared<ReproduceFlags>();
      auto* sub = app.add_subcommand(
          "reproduce", "regenerate the seed paper's Tables 3 and 4 (plus exact timing and bounds)");
      sub->add_option("instance", f->instance, "instance JSON file")->required();
      sub->add_option("--plans", f->plans, "GA plans in the tables")
          ->check(CLI::Range(1, 100000))
          ->capture_default_str();
      sub->add_option("--out-dir", f->out_dir, "output folder (default out/NAME)");
      sub->add_option("--memetic-time", f->memetic_time, "seconds for the memetic search")
          ->check(CLI::PositiveNumber)
          ->capture_default_str();
      sub->add_option("--bound-time", f->bound_time, "seconds for the relaxation's bounds")
          ->check(CLI::PositiveNumber)
          ->capture_default_str();
      add_ga_flags(sub, f->ga);
      add_relation_flags(sub, f->relation);
      sub->callback([f] { run(*f); });
    }};

}  // namespace
}  // namespace duet::app
