#include "solvers/pipeline/solve.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <ostream>
#include <sstream>

#include "core/hash.hpp"
#include "solvers/optimal/plan_search.hpp"
#include "solvers/pipeline/stages.hpp"
#include "solvers/search/plan_timer.hpp"
#include "solvers/timing/multi_chain.hpp"

namespace duet {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kFirstPlanGrace = 0.25;  // seconds
constexpr double kExactShare = 0.1;       // of the time limit, for an unproven plan's re-timing
constexpr double kExactCap = 10.0;        // seconds, at most, for it

// One solve of one method on a cell of any number of arms. It keeps what the run shares: the
// clock from SolveControl::start, the limit in force, the phase marks, the plan file's meta block
// (method, seed, settings, and what the method adds) and the result being filled; the cell's plan
// timer (plan_timer.hpp), and on two arms the GA's evaluator.
class Solver {
 public:
  Solver(const Instance& instance, const CellConflicts& conflicts, const SolveOptions& options,
         const SolveControl& control)
      : opt_(options),
        ctl_(control),
        limit_(options.effective_time_limit()),
        inst_(instance),
        cell_(conflicts),
        timer_(make_plan_timer(instance, conflicts)) {
    if (instance.num_arms() == 2) eval_.emplace(instance, conflicts.two_arm());
    meta_ = {{"method", std::string(to_string(options.method))},
             {"seed", options.seed},
             {"settings", options.settings()}};
    meta_["settings"]["time_limit"] =
        std::isfinite(limit_) ? nlohmann::json(limit_) : nlohmann::json(nullptr);
    res_.method = options.method;
    mark_ = elapsed();  // phases count from the solve's start, not the caller's clock
    if (mark_ > 0) res_.phases.push_back({"load", mark_});
  }

  SolveResult run() {
    switch (opt_.method) {
      case Method::SyncGa:
        sync_ga();
        break;
      case Method::SeedHeuristic:
        paper();
        break;
      case Method::Exact:
        exact();
        break;
      case Method::Relaxation:
        relaxation();
        break;
      case Method::Memetic:
        memetic();
        break;
      case Method::Optimal:
        optimal();
        break;
    }
    res_.seconds = elapsed();
    return std::move(res_);
  }

 private:
  [[nodiscard]] double elapsed() const {
    return std::chrono::duration<double>(Clock::now() - ctl_.start).count();
  }
  // The caller's stop, or `seconds` from now.
  [[nodiscard]] Termination within(double seconds) const {
    return Termination::after_seconds(seconds) || ctl_.stop;
  }
  // Records how long the phase since the last mark took.
  void phase(const std::string& name) {
    const double now = elapsed();
    res_.phases.push_back({name, now - mark_});
    mark_ = now;
  }
  // The time the re-timing of an unproven plan may take, kept out of the earlier phases'
  // budgets; none where the timer proves every timing (two arms).
  [[nodiscard]] double exact_reserve() const {
    if (timer_->exact()) return 0.0;
    return std::isfinite(limit_) ? std::min(kExactCap, kExactShare * limit_) : kExactCap;
  }

  // The outcome without a plan: `status` says why, `why` in a line. A stop is named with the
  // limit that made it.
  void no_plan(SolveStatus status, const std::string& why) {
    res_.status = status;
    if (status == SolveStatus::Interrupted) {
      res_.message = "no plan found before the interrupt";
    } else if (status == SolveStatus::TimeLimit) {
      std::ostringstream what;
      what << "no plan found within the time limit of " << limit_ << " s";
      res_.message = what.str();
    } else {
      res_.message = why;
    }
  }

  // The plan file, verified, with the meta block written once from the result so far.
  void write(const Plan& plan, const Schedule& schedule, const std::string& timing) {
    meta_["status"] = to_string(res_.status);
    res_.file = verified_plan(inst_, cell_, plan, schedule, timing, meta_);
    phase("verify");
  }

  // A plan timed by the cell's timer: its timing when proven optimal, else the branch and bound
  // again without the node budget, within the reserve (its lower bound on the sequences' timing
  // goes into the meta block).
  void write_timed(const Plan& plan, MultiChainSchedule timing) {
    if (!timer_->exact()) {
      const MultiChainProblem problem = multi_chain_problem(inst_, cell_, plan);
      if (timing.status != SolveStatus::Optimal) {
        MultiChainSchedule exact = solve_multi_chain_exact(
            problem, within(std::max(0.0, std::min(exact_reserve(), limit_ - elapsed()))));
        if (exact.status == SolveStatus::Optimal ||
            (exact.has_schedule() && exact.makespan < timing.makespan))
          timing = std::move(exact);
      }
      meta_["timing_lower_bound"] = pairwise_lower_bound(problem);  // of these sequences
      phase("timing");
    }
    write(plan, schedule_from_starts(inst_, plan, timing.start),
          timing.status == SolveStatus::Optimal ? "exact-async" : "branch-and-bound");
  }

  // Two arms: the synchronized GA keeping its `keep_best` best plans, searching for `share` of
  // the limit. False (and the outcome without a plan) when it found none.
  bool ga_start(int keep_best, double share) {
    SyncGaOptions go = opt_.ga;
    go.seed = derive_seed(opt_.seed, kGaSeed);
    // The GA's share ends its search; only the whole solve's limit (or a signal) abandons its
    // first plan, which every method needs. That plan gets kFirstPlanGrace even when loading
    // (a relation built without its cache) used up the limit: on a small cell it takes
    // milliseconds, and a plan a moment late beats none.
    res_.ga = run_ga_start(*eval_, go, keep_best, within(share * limit_ - elapsed()), ctl_.progress,
                           within(std::max(limit_ - elapsed(), kFirstPlanGrace)));
    res_.status = res_.ga->status;
    phase("ga");
    if (res_.ga->best.empty()) {
      no_plan(res_.ga->status, "no conflict-free synchronized plan found (" +
                                   std::string(to_string(res_.ga->status)) + ")");
      return false;
    }
    if (ctl_.progress)
      *ctl_.progress << "sync-ga: " << res_.ga->generations << " generations, "
                     << res_.ga->evaluations << " evaluations in " << res_.ga->seconds << " s ("
                     << static_cast<long>(static_cast<double>(res_.ga->evaluations) /
                                          std::max(1e-9, res_.ga->seconds))
                     << "/s)\n";
    return true;
  }

  void sync_ga() {
    if (!ga_start(1, 1.0)) return;
    const SyncPlan& best = res_.ga->best[0];
    write(plan_of(inst_, best), sync_schedule(*eval_, best), "sync");
  }

  void paper() {
    if (!ga_start(opt_.plans, 1.0)) return;
    const std::vector<PaperResult> timed = paper_timings(*eval_, res_.ga->best);
    std::vector<double> ends;
    for (const PaperResult& r : timed) ends.push_back(r.timing.end);
    const std::size_t best = first_best(ends);
    phase("timing");
    meta_["ga_rank"] = best + 1;
    meta_["ga_makespan"] = res_.ga->makespans[best];
    meta_["desynchronized_steps"] = timed[best].timing.desynchronized();
    write(plan_of(inst_, res_.ga->best[best]), timed[best].schedule, "paper-async");
  }

  // A phase after the GA cut short by the limit or a signal: the solve's status says so.
  void cut_short(const Termination& stop) {
    res_.status = stop.status_if_stopped(SolveStatus::TimeLimit);
  }

  // When the limit leaves no time for any exact timing: the GA's best plan with its own
  // synchronized schedule (verified like every other), the status saying why.
  void sync_fallback(const Termination& stop) {
    cut_short(stop);
    meta_["ga_rank"] = 1;
    meta_["ga_makespan"] = res_.ga->makespans[0];
    const SyncPlan& best = res_.ga->best[0];
    write(plan_of(inst_, best), sync_schedule(*eval_, best), "sync");
  }

  void exact() {
    // The GA ends at 90 % of a limit, so that its best plans can still be timed (one exact
    // timing of a large cell's plan takes a second or more).
    if (!ga_start(opt_.plans, std::isfinite(limit_) ? 0.9 : 1.0)) return;
    // Then the plans in rank order while one more timing fits in the limit (a timing looks up
    // about the conflicts an alignment does: budgeted at the GA's longest alignment).
    const Termination limit = within(limit_ - elapsed() - res_.ga->longest_alignment);
    const std::vector<TimedEventSchedule> timed =
        exact_timings(inst_, cell_.two_arm(), res_.ga->best, limit);
    if (timed.empty()) {
      phase("timing");
      sync_fallback(limit);
      return;
    }
    if (timed.size() < res_.ga->best.size()) {
      cut_short(limit);
      meta_["timed_plans"] = timed.size();
    }
    std::vector<double> makespans;
    for (const TimedEventSchedule& t : timed) makespans.push_back(t.makespan);
    const std::size_t best = first_best(makespans);
    phase("timing");
    const Plan plan = plan_of(inst_, res_.ga->best[best]);
    meta_["ga_rank"] = best + 1;
    meta_["ga_makespan"] = res_.ga->makespans[best];
    write(plan, schedule_from_starts(inst_, plan, timed[best].start_a, timed[best].start_b),
          "exact-async");
  }

  void relaxation() {
    // The baseline the memetic search starts from: the relaxation's tours, timed by the cell's
    // timer, one plan after the other while one more timing fits.
    RelaxationSeedOptions so = opt_.relaxation;
    so.seed = derive_seed(opt_.seed, kRelaxationSeed);
    const double reserve = exact_reserve();
    const Termination limit = within(limit_ - elapsed() - reserve);
    // The tours get 80 % of a limit, their timings (a second or more each on a large cell) the
    // rest.
    const Termination tours =
        std::isfinite(limit_) ? within(0.8 * limit_ - elapsed() - reserve) : limit;
    const std::vector<Plan> plans = relaxation_plans(inst_, so, tours);
    const bool cut = tours.should_stop();  // the heuristic runs were stopped
    Plan best;
    MultiChainSchedule best_timing;  // kept, so that the best plan is not timed twice
    std::size_t timed = 0;
    double longest = 0.0;  // seconds of one timing: the next starts only if one more fits
    for (const Plan& p : plans) {
      if (limit.should_stop() || limit.remaining_seconds() < longest) break;
      const auto t0 = Clock::now();
      MultiChainSchedule t = timer_->timing(p);
      longest = std::max(longest, std::chrono::duration<double>(Clock::now() - t0).count());
      ++timed;
      if (t.has_schedule() && t.makespan < best_timing.makespan)
        best_timing = std::move(t), best = p;
    }
    phase("relaxation_starts");
    if (!best_timing.has_schedule()) {
      if (limit.should_stop()) return no_plan(limit.status_if_stopped(SolveStatus::TimeLimit), "");
      return no_plan(SolveStatus::NotFound, so.runs == 0
                                                ? "no relaxation tours within the limits"
                                                : "every set of relaxation tours deadlocks");
    }
    res_.status = SolveStatus::Feasible;
    if (cut || timed < plans.size()) cut_short(timed < plans.size() ? limit : tours);
    write_timed(best, std::move(best_timing));
  }

  // Two arms: the GA's best plan, timed exactly and verified at once: the plan a run stopped
  // before the search gets, and the history's first point. On a 1 000-task cell the bound and
  // the start tours take a minute before the search times anything. It runs even after a
  // signal (one exact timing: seconds at most on the largest cells), so that the plan written
  // then is timed exactly.
  std::optional<PlanFile> first_ga_plan() {
    if (!(within(limit_ - elapsed()).remaining_seconds() > 2.0 * res_.ga->longest_alignment))
      return std::nullopt;
    std::optional<PlanFile> first;
    const Plan plan = plan_of(inst_, res_.ga->best[0]);
    const MultiChainSchedule t = timer_->timing(plan);  // the search counts its own timings
    if (t.status == SolveStatus::Optimal) {
      first = verified_plan(inst_, cell_, plan, schedule_from_starts(inst_, plan, t.start),
                            "exact-async", {});
      res_.history.emplace_back(elapsed(), first->schedule.makespan);
    }
    phase("ga_timing");
    return first;
  }

  // The plan file of `first`, with the meta block as it stands when it is returned.
  void write_first(PlanFile first) {
    meta_["status"] = to_string(res_.status);
    res_.file = std::move(first);
    res_.file->meta = meta_;
    res_.file->meta["ga_rank"] = 1;
    res_.file->meta["ga_makespan"] = res_.ga->makespans[0];
  }

  void memetic() {
    // Two arms start from the GA's plans too (the synchronized GA plans two arms only).
    const bool ga = eval_.has_value();
    if (ga && !ga_start(opt_.plans, opt_.ga_share)) return;
    std::optional<PlanFile> first;
    if (ga) first = first_ga_plan();
    const double eps = opt_.memetic.cost_epsilon;
    const double reserve = exact_reserve();
    MemeticStageOptions so;
    so.seed = opt_.seed;
    so.bound.time_limit = std::max(0.1, std::min(opt_.bound_time, opt_.bound_share * limit_));
    so.bound.branch_and_cut = false;
    so.relaxation = opt_.relaxation;
    so.memetic = opt_.memetic;
    so.conflicts = &cell_;
    // Every phase's budget also ends with the whole solve's; the children are the search's
    // iterations.
    MemeticStage stage = run_memetic_stage(
        *timer_, ga ? res_.ga->best : std::vector<SyncPlan>{}, so,
        within(limit_ - elapsed() - reserve),
        [&] { return within(std::min(opt_.relaxation_share * limit_, limit_ - elapsed())); },
        [&] {
          return within(std::max(0.0, limit_ - elapsed() - reserve)) ||
                 Termination::after_iterations(children_limit_);
        },
        ctl_.progress);
    for (const PhaseTime& p : stage.phases) res_.phases.push_back(p);
    mark_ = elapsed();
    if (stage.lower_bound > 0) {
      res_.lower_bound = stage.lower_bound;
      res_.lower_bound_method = stage.lower_method;
    }
    const MemeticResult& r = stage.result;
    if (!r.has_plan()) {
      // Stopped before the search could time a start plan: the GA's best, as it is.
      if (ga && (r.status == SolveStatus::TimeLimit || r.status == SolveStatus::Interrupted)) {
        if (!first) return sync_fallback(within(limit_ - elapsed()));
        cut_short(within(limit_ - elapsed()));
        write_first(std::move(*first));
        res_.seconds_to_best = res_.history.front().first;
        return;
      }
      return no_plan(r.status, "every set of start plans deadlocks");
    }
    res_.status = r.status;
    // The search's clock starts with its own phase; the history counts from the solve's start.
    const double offset = std::chrono::duration<double>(stage.search_start - ctl_.start).count();
    for (const auto& [t, v] : r.history)
      if (res_.history.empty() || v < res_.history.back().second - eps)
        res_.history.emplace_back(offset + t, v);
    res_.seconds_to_best = res_.history.empty() ? 0.0 : res_.history.back().first;
    meta_["children"] = r.generations;
    meta_["timings"] = r.evaluations;
    if (ctl_.progress)
      *ctl_.progress << "memetic: " << r.generations << " children, " << r.evaluations
                     << (timer_->exact() ? " exact timings (" : " timings (") << r.skipped
                     << " moves pruned by the bound) in " << r.seconds << " s; best found after "
                     << r.seconds_to_best << " s\n";
    if (first && first->schedule.makespan < r.makespan - eps) {
      // The search was cut before it timed the GA's plans (it times the relaxation's first).
      write_first(std::move(*first));
      phase("verify");
    } else {
      write_timed(r.best, std::move(stage.timing));
    }
    res_.search = std::move(stage.result);
    // An unproven plan's re-timing can only shorten it: the history's last point follows it.
    if (!res_.history.empty() && res_.makespan() < res_.history.back().second - 1e-12)
      res_.history.emplace_back(elapsed(), res_.makespan());
  }

  // Small cells: the memetic search's plan (start_share of the limit) is the incumbent of the
  // branch and bound over plans (solvers/optimal/plan_search.hpp), which gets the rest and
  // decides the status: optimal when it ends, else the stop's, with its bound.
  void optimal() {
    const double full = limit_;
    limit_ = opt_.start_share * full;
    children_limit_ = std::min(children_limit_, static_cast<std::uint64_t>(opt_.start_children));
    memetic();
    limit_ = full;
    std::vector<Plan> starts;
    if (res_.file) starts.push_back(res_.file->plan);
    const PlanSearchResult r = search_plans(
        inst_, cell_, starts,
        within(limit_ - elapsed()) ||
            Termination::after_iterations(static_cast<std::uint64_t>(opt_.node_limit)));
    phase("plan_search");
    res_.status = r.status;
    const nlohmann::json stats = {
        {"nodes", r.nodes}, {"leaves", r.leaves}, {"root_bound", r.root_bound}};
    meta_["plan_search"] = stats;
    if (std::isfinite(r.lower) && (!res_.lower_bound || r.lower > *res_.lower_bound)) {
      res_.lower_bound = r.lower;
      res_.lower_bound_method = "plan_search";
    }
    if (r.plan && (!res_.file || r.upper < res_.makespan())) {
      res_.message.clear();
      write(*r.plan, schedule_from_starts(inst_, *r.plan, r.timing.start),
            r.timing.status == SolveStatus::Optimal ? "exact-async" : "branch-and-bound");
      res_.history.emplace_back(elapsed(), res_.makespan());
      res_.seconds_to_best = elapsed();
    } else if (res_.file) {
      res_.file->meta["status"] = to_string(res_.status);
      res_.file->meta["plan_search"] = stats;
    } else if (r.status == SolveStatus::Infeasible) {
      no_plan(r.status, "every plan deadlocks (the plan search proved it)");
    } else {
      no_plan(r.status, "no plan found");
    }
  }

  const SolveOptions& opt_;
  const SolveControl& ctl_;
  double limit_ = 0.0;
  std::uint64_t children_limit_ = static_cast<std::uint64_t>(opt_.children);  // the memetic's
  double mark_ = 0.0;
  nlohmann::json meta_;
  SolveResult res_;
  const Instance& inst_;
  const CellConflicts& cell_;
  std::unique_ptr<PlanTimer> timer_;
  std::optional<SyncEvaluator> eval_;  // two arms: the GA's evaluator
};

}  // namespace

OptionTable SolveOptions::table() {
  return OptionTable("solve")
      .choice("method",
              {method_names(), [this] { return std::string(to_string(method)); },
               [this](const std::string& v) { method = method_from_string(v); }},
              "sync-ga: the synchronized GA; paper: GA then the partially asynchronous heuristic "
              "on the N best plans; exact: GA then the optimal timing of the N best plans' "
              "sequences; relaxation: the collision-free relaxation's tours, timed exactly; "
              "memetic: search on the exact makespan from both; optimal: branch and bound over "
              "plans from the memetic's (small cells)")
      .integer("seed", seed, "random seed of the whole solve")
      .number("time_limit", time_limit,
              "wall-clock limit in seconds for the whole solve (the best plan so far is kept; "
              "memetic default 60 unless --children is given; optimal default 60)",
              0.0, 1e9, true, true, "s")
      .integer("plans", plans, "N: GA plans handed to the heuristic, the exact timing, the search",
               1, 100000)
      .integer("children", children, "memetic: limit on children (deterministic with a seed)", 1,
               1e18)
      .number("bound_time", bound_time, "memetic: seconds for the relaxation's lower bound", 0.0,
              1e9, true, false, "s")
      .number("ga_share", ga_share, "memetic: share of the time limit for the GA start", 0.0, 1.0,
              true)
      .number("relaxation_share", relaxation_share,
              "memetic: share of the time limit for the relaxation's start tours", 0.0, 1.0, true)
      .number("bound_share", bound_share, "memetic: share of the time limit for the lower bound",
              0.0, 1.0, true)
      .number("start_share", start_share,
              "optimal: share of the time limit for the memetic's start plan", 0.0, 1.0, true)
      .integer("start_children", start_children,
               "optimal: at most this many memetic children for the start plan", 1, 1e18)
      .integer("node_limit", node_limit,
               "optimal: at most this many nodes of the branch and bound (deterministic with "
               "--start-children and time enough)",
               1, 1e18);
}

std::vector<OptionTable> SolveOptions::tables() {
  return {table(), ga.table(), relaxation.table(), memetic.table()};
}

void SolveOptions::validate() const {
  SolveOptions c = *this;
  for (const OptionTable& t : c.tables()) t.validate();
}

std::vector<std::string> SolveOptions::non_defaults() const {
  SolveOptions now = *this, defaults;
  const auto a = now.tables(), b = defaults.tables();
  std::vector<std::string> out;
  for (std::size_t k = 0; k < a.size(); ++k)
    for (const std::string& s : duet::non_defaults(a[k], b[k])) out.push_back(s);
  return out;
}

nlohmann::json SolveOptions::settings() const {
  SolveOptions c = *this;
  nlohmann::json j = c.table().to_json();
  if (method != Method::Relaxation) j["ga"] = c.ga.table().to_json();
  const bool searches = method == Method::Memetic || method == Method::Optimal;
  if (method == Method::Relaxation || searches) j["relaxation"] = c.relaxation.table().to_json();
  if (searches) j["memetic"] = c.memetic.table().to_json();
  return j;
}

double SolveOptions::effective_time_limit() const {
  // optimal: the children limit its start only, never the branch and bound.
  if (method == Method::Optimal && !(time_limit < std::numeric_limits<double>::infinity()))
    return kDefaultMemeticLimit;
  if (method == Method::Memetic && !children_limited() &&
      !(time_limit < std::numeric_limits<double>::infinity()))
    return kDefaultMemeticLimit;
  return time_limit;
}

std::optional<double> SolveResult::gap() const {
  if (!file || !lower_bound || !(*lower_bound > 0)) return std::nullopt;
  return (makespan() - *lower_bound) / *lower_bound;
}

SolveResult solve(const Instance& instance, const CellConflicts& conflicts,
                  const SolveOptions& options, const SolveControl& control) {
  check_method_applies(instance, options.method);
  options.validate();
  return Solver(instance, conflicts, options, control).run();
}

SolveResult solve(const Instance& instance, const ConflictRelation& relation,
                  const SolveOptions& options, const SolveControl& control) {
  return solve(instance, CellConflicts::view(instance, relation), options, control);
}

nlohmann::json summary_json(const SolveResult& r) {
  nlohmann::json j = {{"method", std::string(to_string(r.method))},
                      {"status", std::string(to_string(r.status))},
                      {"seconds", r.seconds}};
  j["timing"] = r.file ? nlohmann::json(r.file->timing) : nlohmann::json(nullptr);
  j["makespan"] = r.file ? nlohmann::json(r.makespan()) : nlohmann::json(nullptr);
  if (!r.file) j["error"] = r.message;
  j["lower_bound"] = r.lower_bound ? nlohmann::json(*r.lower_bound) : nlohmann::json(nullptr);
  j["gap"] = r.gap() ? nlohmann::json(*r.gap()) : nlohmann::json(nullptr);
  if (r.lower_bound) j["lower_bound_method"] = r.lower_bound_method;
  nlohmann::json phases = nlohmann::json::object();
  for (const PhaseTime& p : r.phases) phases[p.phase] = p.seconds;
  j["phases"] = phases;
  if (r.ga) {
    j["ga_best"] =
        r.ga->makespans.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.ga->makespans[0]);
    j["plans"] = r.ga->best.size();
    j["ga"] = {{"status", std::string(to_string(r.ga->status))},
               {"generations", r.ga->generations},
               {"evaluations", r.ga->evaluations},
               {"seconds", r.ga->seconds}};
  }
  if (r.search) {
    j["history"] = r.history;
    j["seconds_to_best"] = r.seconds_to_best;
    nlohmann::json ops = nlohmann::json::object();
    for (const OperatorStats& o : r.search->operators)
      ops[o.name] = {{"applied", o.applied}, {"improved", o.improved}};
    j["search"] = {{"children", r.search->generations},
                   {"timings", r.search->evaluations},
                   {"pruned", r.search->skipped},
                   {"seconds", r.search->seconds},
                   {"operators", ops}};
  }
  return j;
}

}  // namespace duet
