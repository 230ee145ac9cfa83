#include "solvers/pipeline/reproduce.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/hash.hpp"
#include "solvers/pipeline/stages.hpp"
#include "solvers/search/plan_timer.hpp"

namespace duet {
namespace {

std::string fmt(double v, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string table(const std::vector<ReproduceRow>& rows, const std::string& title, double lb) {
  std::ostringstream os;
  os << "### " << title
     << "\n\n| GA rank | GA total (s) | heuristic (s) | difference (s) | exact (s) | desync. steps "
        "| gap of exact to LB |\n"
     << "| ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const ReproduceRow& r : rows)
    os << "| " << r.rank << " | " << fmt(r.sync) << " | " << fmt(r.paper) << " | "
       << fmt(r.sync - r.paper) << " | " << fmt(r.exact) << " | " << r.desync << "/" << r.steps
       << " | " << (lb > 0 ? fmt(100.0 * (r.exact - lb) / lb, 1) + " %" : "-") << " |\n";
  return os.str() + "\n";
}

nlohmann::json settings_json(const ReproduceOptions& o) {
  ReproduceOptions c = o;
  nlohmann::json j = c.table().to_json();
  j["ga"] = c.ga.table().to_json();
  j["relaxation"] = c.relaxation.table().to_json();
  j["memetic"] = c.memetic.table().to_json();
  return j;
}

}  // namespace

OptionTable ReproduceOptions::table() {
  return OptionTable("reproduce")
      .integer("seed", seed, "random seed")
      .integer("plans", plans, "GA plans in the tables", 1, 100000)
      .number("ga_time_limit", ga_time_limit, "seconds for the GA (default: its generation limit)",
              0.0, 1e9, true, true, "s")
      .number("memetic_time", memetic_time, "seconds for the memetic search", 0.0, 1e9, true, false,
              "s")
      .number("bound_time", bound_time, "seconds for the relaxation's bounds", 0.0, 1e9, true,
              false, "s");
}

void ReproduceOptions::validate() const {
  ReproduceOptions c = *this;
  c.table().validate();
  c.ga.table().validate();
  c.relaxation.table().validate();
  c.memetic.table().validate();
}

ReproduceResult reproduce(const Instance& instance, const ConflictRelation& relation,
                          const ReproduceOptions& options, const SolveControl& control) {
  options.validate();
  ReproduceResult r;
  const SyncEvaluator eval(instance, relation);
  SyncGaOptions go = options.ga;
  go.seed = derive_seed(options.seed, kGaSeed);
  r.ga = run_ga_start(eval, go, options.plans,
                      Termination::after_seconds(options.ga_time_limit) || control.stop,
                      control.progress, control.stop);
  r.status = r.ga.status;
  if (r.ga.best.empty()) {  // the tables need plans: the outcome says why there are none
    r.message =
        "no conflict-free synchronized plan found (" + std::string(to_string(r.ga.status)) + ")";
    return r;
  }
  const CellConflicts cell = CellConflicts::view(instance, relation);
  const std::vector<PaperResult> paper = paper_timings(eval, r.ga.best);
  const std::vector<TimedEventSchedule> timed = exact_timings(instance, relation, r.ga.best);
  const nlohmann::json meta = {
      {"method", "reproduce"}, {"seed", options.seed}, {"settings", settings_json(options)}};
  for (std::size_t i = 0; i < r.ga.best.size(); ++i) {
    const Plan plan = plan_of(instance, r.ga.best[i]);
    // Every schedule in the table passes the verifier; the best of each kind is kept.
    nlohmann::json m = meta;
    m["ga_rank"] = i + 1;
    PlanFile sync =
        verified_plan(instance, cell, plan, sync_schedule(eval, r.ga.best[i]), "sync", m);
    PlanFile heur = verified_plan(instance, cell, plan, paper[i].schedule, "paper-async", m);
    PlanFile exact = verified_plan(
        instance, cell, plan,
        schedule_from_starts(instance, plan, timed[i].start_a, timed[i].start_b), "exact-async", m);
    const ReproduceRow row{static_cast<int>(i + 1),
                           r.ga.makespans[i],
                           paper[i].timing.end,
                           timed[i].makespan,
                           paper[i].timing.desynchronized(),
                           r.ga.best[i].size(),
                           paper[i].timing.exceptional > 0};
    r.exceptional_plans += row.exceptional;
    r.rows.push_back(row);
    if (i == 0) r.best_sync = std::move(sync);
    if (i == 0 || row.paper < r.rows[r.best_paper].paper)
      r.best_paper = i, r.best_paper_file = std::move(heur);
    if (i == 0 || row.exact < r.rows[r.best_exact].exact)
      r.best_exact = i, r.best_exact_file = std::move(exact);
  }

  // The collision-free relaxation: the heuristic value the paper calls "ideal", and a
  // proven lower bound (every plan's makespan is at least this); then duet's own search on the
  // exact objective, started from the relaxation's tours and all the GA plans.
  MemeticStageOptions so;
  so.seed = options.seed;
  so.bound.time_limit = options.bound_time;
  so.relaxation = options.relaxation;
  so.memetic = options.memetic;
  so.time_relaxation_tours = true;
  so.conflicts = &cell;
  ExactPlanTimer timer(instance, relation);
  MemeticStage stage = run_memetic_stage(
      timer, r.ga.best, so, control.stop, [&] { return control.stop; },
      [&] { return Termination::after_seconds(options.memetic_time) || control.stop; }, nullptr);
  r.bound = stage.bound.value_or(BoundReport{});
  r.collision = stage.collision;
  r.lower_bound = stage.lower_bound;
  r.lower_method = stage.lower_method;
  const double lb = r.lower_bound;
  r.relaxation_runs = so.relaxation.runs;
  r.tours_exact = stage.relaxation_exact;
  r.memetic = std::move(stage.result);
  if (!r.memetic.has_plan()) {  // stopped before the search timed a start plan
    r.status = r.memetic.status;
    r.message = "the memetic search was stopped before it timed a plan";
    return r;
  }
  r.memetic_timing.status = stage.timing.status;
  r.memetic_timing.makespan = stage.timing.makespan;
  r.memetic_timing.start_a = stage.timing.start.at(0);
  r.memetic_timing.start_b = stage.timing.start.at(1);
  nlohmann::json m = meta;
  m["method"] = "memetic";
  m["lower_bound"] = lb;
  r.best_memetic = verified_plan(instance, cell, r.memetic.best,
                                 schedule_from_starts(instance, r.memetic.best, stage.timing.start),
                                 "exact-async", m);
  r.complete = true;
  r.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - control.start).count();
  return r;
}

std::string reproduction_markdown(const Instance& instance, const ReproduceResult& res,
                                  const ReproduceOptions& options, const std::string& command) {
  const auto& rows = res.rows;
  const double lb = res.lower_bound;
  std::vector<ReproduceRow> by_paper = rows;
  std::stable_sort(by_paper.begin(), by_paper.end(),
                   [](const ReproduceRow& a, const ReproduceRow& b) { return a.paper < b.paper; });
  const ReproduceRow& r1 = rows[0];
  const ReproduceRow& rp = rows[res.best_paper];
  const ReproduceRow& rx = rows[res.best_exact];
  double red_min = 1e300, red_max = 0.0, gain_sum = 0.0;
  for (const ReproduceRow& r : rows) {
    red_min = std::min(red_min, r.sync - r.paper);
    red_max = std::max(red_max, r.sync - r.paper);
    gain_sum += r.paper - r.exact;
  }
  const auto& ga = res.ga;
  const auto& mem = res.memetic;
  const auto& bound = res.bound;
  std::ostringstream md;
  md << "# Reproduction of Chung and Hwang (2020) on " << instance.name() << "\n\n";
  if (ga.status == SolveStatus::Interrupted || mem.status == SolveStatus::Interrupted ||
      bound.status == SolveStatus::Interrupted)
    md << "**Interrupted** (SIGINT or SIGTERM): the GA, the bound or the search below stopped "
          "early.\n\n";
  md << "Command: `" << command << "` (" << fmt(res.seconds, 1) << " s; GA " << ga.generations
     << " generations, " << ga.evaluations << " fitness evaluations, "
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
     << "| plans meeting the exceptional case (8) | " << res.exceptional_plans << " of "
     << rows.size() << " |\n"
     << "| best exact timing of the same plans | " << fmt(rx.exact) << " s, from GA rank "
     << rx.rank << "; mean gain over the heuristic "
     << fmt(gain_sum / static_cast<double>(rows.size())) << " s |\n"
     << "| memetic search on the exact makespan (" << fmt(options.memetic_time, 0)
     << " s, from the relaxation's tours and all GA plans) | " << fmt(mem.makespan) << " s ("
     << fmt(100.0 * (mem.makespan - r1.sync) / r1.sync, 1)
     << " % vs the best GA plan; gap to the bound "
     << (lb > 0 ? fmt(100.0 * (mem.makespan - lb) / lb, 2) + " %" : std::string("-")) << "; "
     << mem.evaluations << " exact timings) |\n"
     << "| \"ideal\" (the collision-free relaxation's best tours, found by "
     << (bound.upper_method == "branch_and_cut" ? "branch and cut" : "the routing heuristic")
     << (bound.status == SolveStatus::Optimal ? "; proven optimal for the relaxation" : "")
     << "; collisions ignored, not a plan) | " << fmt(bound.upper_bound) << " s ("
     << fmt(100.0 * (bound.upper_bound - r1.sync) / r1.sync, 1) << " % vs the best GA plan) |\n"
     << "| the relaxation's tours (" << res.relaxation_runs << " heuristic runs), exactly timed | "
     << (std::isfinite(res.tours_exact) ? fmt(res.tours_exact) + " s" : std::string("all deadlock"))
     << " |\n"
     << "| proven lower bound of the relaxation | " << fmt(bound.lower_bound) << " s ("
     << bound.lower_method << ", " << to_string(bound.status) << ", gap "
     << fmt(100.0 * bound.gap, 2) << " %) |\n";
  if (res.collision)
    md << "| proven lower bound counting collisions, on every plan | " << fmt(res.collision->bound)
       << " s (" << res.collision->method << ", " << res.collision->clique_cuts
       << " clique cuts) |\n";
  md << "\n"
     << table(rows, "Table 3: by GA rank", lb)
     << table(by_paper, "Table 4: by heuristic result", lb);
  return md.str();
}

std::string reproduction_csv(const ReproduceResult& res) {
  std::ostringstream csv;
  csv << "ga_rank,ga_total_s,heuristic_s,difference_s,exact_s,desynchronized_steps,steps,"
         "exceptional\n";
  for (const ReproduceRow& r : res.rows)
    csv << r.rank << "," << fmt(r.sync, 6) << "," << fmt(r.paper, 6) << ","
        << fmt(r.sync - r.paper, 6) << "," << fmt(r.exact, 6) << "," << r.desync << "," << r.steps
        << "," << r.exceptional << "\n";
  return csv.str();
}

}  // namespace duet
