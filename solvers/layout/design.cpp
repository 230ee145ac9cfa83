#include "solvers/layout/design.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <ostream>
#include <sstream>

#include "core/hash.hpp"
#include "model/conflict_cache.hpp"
#include "model/relaxation.hpp"
#include "solvers/bounds/heuristic.hpp"

namespace duet {
namespace {

using Clock = std::chrono::steady_clock;

const std::vector<std::string> kMethods = {"nlopt", "grid"};
const std::vector<std::string> kGlobals = {"direct-l",   "crs2",   "isres", "grid",
                                           "reach-grid", "random", "none"};
const std::vector<std::string> kLocals = {"ipopt", "slsqp", "none"};

template <class E>
OptionTable::Choice choice_of(const std::vector<std::string>& names, E& field) {
  return {names, [&names, &field] { return names[static_cast<std::size_t>(field)]; },
          [&names, &field](const std::string& v) {
            for (std::size_t k = 0; k < names.size(); ++k)
              if (names[k] == v) field = static_cast<E>(k);
          }};
}

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// A necessary condition, checked before any solve: every task can come within the outer reach
// (L1 + L2) of one of its allowed arms somewhere in the region. Throws InputError naming the
// first task that cannot.
void check_region_reach(const Instance& today, const LayoutSpace& space) {
  const auto& r = space.ranges();
  const Placement at_today = space.placement(space.today());
  auto box_distance = [](const Vec2& p, double x0, double x1, double y0, double y1) {
    const double dx = std::max({x0 - p.x(), 0.0, p.x() - x1});
    const double dy = std::max({y0 - p.y(), 0.0, p.y() - y1});
    return std::hypot(dx, dy);
  };
  for (const Task& t : today.tasks()) {
    bool possible = false;
    for (int a = 0; a < today.num_arms() && !possible; ++a) {
      if (!t.allowed[a]) continue;
      const ArmModel& arm = today.arm(a);
      const double reach = arm.link1.value() + arm.link2.value();
      double nearest = 0.0;
      if (space.vary() == LayoutVary::Bases) {
        const auto k = static_cast<std::size_t>(3 * a);
        nearest = box_distance(t.point, r[k].lo, r[k].hi, r[k + 1].lo, r[k + 1].hi);
      } else {  // the task moves on a circle about the shifted pivot
        const Vec2 c = at_today.pivot;
        nearest = box_distance(arm.base, c.x() + r[0].lo, c.x() + r[0].hi, c.y() + r[1].lo,
                               c.y() + r[1].hi) -
                  (t.point - c).norm();
      }
      possible = nearest <= reach;
    }
    if (!possible) {
      std::ostringstream os;
      os << "task id " << t.id << " at (" << t.point.x() << ", " << t.point.y()
         << ") is beyond the reach of every allowed arm from anywhere in the region";
      throw InputError("region", os.str());
    }
  }
}

// "NAME-layout", the name cut (at a UTF-8 boundary) so that it stays within the 200 bytes an
// instance name may have.
std::string layout_name(const std::string& name) {
  const std::string suffix = "-layout";
  std::size_t keep = std::min(name.size(), 200 - suffix.size());
  while (keep > 0 && keep < name.size() && (static_cast<unsigned char>(name[keep]) & 0xC0) == 0x80)
    --keep;
  return name.substr(0, keep) + suffix;
}

}  // namespace

OptionTable LayoutOptions::table() {
  return OptionTable("layout")
      .choice("method", choice_of(kMethods, method),
              "nlopt: the global stage --global then the local stage --local; grid: the old "
              "baseline, a plain grid over the whole box with the same evaluations and no local "
              "stage (--global grid --local none)")
      .choice("global", choice_of(kGlobals, global),
              "global stage: NLopt's DIRECT-L, CRS2 (local mutation) or ISRES; or a baseline "
              "with the same evaluations: grid (the whole box), reach-grid (a grid over the reach "
              "box, its points that pass the reach check), random (uniform draws over the "
              "reach box that pass it); or none (today's layout alone: the local stage's "
              "ablation)")
      .choice("local", choice_of(kLocals, local),
              "local stage: Ipopt or NLopt's SLSQP on the fixed-sequence NLP, or none")
      .integer("evaluations", evaluations, "proxy evaluations of the global stage", 1, 1e9)
      .integer("proxy_iterations", proxy_iterations,
               "routing-heuristic iterations of one proxy evaluation", 0, 1e9)
      .integer("sequence_iterations", sequence_iterations,
               "routing-heuristic iterations when the local stage re-sequences", 0, 1e12)
      .integer("rounds", rounds, "alternations of layout and sequences in the local stage", 0, 1000)
      .integer("local_starts", local_starts,
               "local stage starts: the global stage's best layouts and today's", 1, 100)
      .number("solve_time", solve_time,
              "seconds of each verified memetic solve (today's cell and the new one)", 0.0, 1e9,
              true, false, "s")
      .number("time_limit", time_limit, "seconds for everything (the best layout so far is kept)",
              0.0, 1e9, true, true, "s")
      .integer("seed", seed, "seed of the proxy, the search and the solves");
}

void LayoutOptions::validate() const {
  validate_options(*this);
  if (method == LayoutMethod::Grid && global != GlobalMethod::DirectL &&
      global != GlobalMethod::Grid)
    throw UsageError("--global", std::string(to_string(global)) +
                                     " with --method grid, which is the plain grid alone: give "
                                     "--method nlopt --global " +
                                     to_string(global));
  if (method == LayoutMethod::Grid && local == LocalMethod::Slsqp)
    throw UsageError("--local",
                     "slsqp with --method grid, which has no local stage: give "
                     "--method nlopt --global grid --local slsqp");
  if (method == LayoutMethod::Nlopt && global == GlobalMethod::None && local == LocalMethod::None)
    throw UsageError("--local",
                     "none with --global none searches nothing: give a local stage "
                     "or a global method");
}
std::vector<std::string> LayoutOptions::non_defaults() const {
  return options_non_defaults(*this);
}
nlohmann::json LayoutOptions::to_json() const {
  return options_json(*this);
}

namespace {

// One run of design_layout, stage by stage (the numbers are the stages of layout.hpp): the
// verified solve of today's cell, the global stage on the proxy, the local stage (NLP on the
// layout, then sequences) from each start, and the chosen cell's verified solve.
class LayoutDesign {
 public:
  LayoutDesign(const Instance& today, const LayoutSpace& space, const LayoutOptions& options,
               const ConflictOptions& conflict, const SolveControl& control)
      : today_(today),
        space_(space),
        opt_(options),
        conflict_(conflict),
        t0_(control.start),
        // after_seconds takes +inf (no limit) as "never"; the clock started at control.start.
        overall_(control.stop ||
                 Termination::after_seconds(options.time_limit - seconds_since(t0_))),
        log_(control.progress),
        proxy_(today, space, {options.seed, options.proxy_iterations}, overall_) {}

  LayoutResult run() {
    // 1. Today's cell: the incumbent.
    r_.today.layout = space_.today();
    r_.today.proxy = proxy_.today_value();
    if (log_) *log_ << "layout: today's proxy " << r_.today.proxy << " s; solving today's cell\n";
    verified(today_, r_.today, false);
    if (log_ && r_.today.solve)
      *log_ << "layout: today's cell: makespan " << r_.today.solve->makespan() << " s\n";
    std::vector<double> best = global_stage();
    double best_proxy = std::numeric_limits<double>::infinity();  // the local stage's busy time
    if (opt_.local_stage() && r_.global.best_value.feasible && !overall_.should_stop())
      best_proxy = local_stage(best);
    choose(best, best_proxy);
    r_.status = overall_.status_if_stopped(SolveStatus::Feasible);
    r_.seconds = seconds_since(t0_);
    return std::move(r_);
  }

 private:
  void note(const std::string& series, double value) {
    r_.history.push_back({seconds_since(t0_), series, value});
  }

  // A verified solve of `cell` (a fresh relation; the stop applies), or none in the report.
  void verified(const Instance& cell, CellReport& report, bool after_stop) {
    SolveOptions so;
    so.seed = opt_.seed;
    SolveControl c;
    if (after_stop) {  // a short, exact timing of one relaxation run: seconds, not minutes
      so.method = Method::Relaxation;
      so.relaxation.runs = 1;
      so.relaxation.iterations = opt_.sequence_iterations;
      // Bounded, as the stop asked for an answer soon; a second signal cannot cut it short.
      so.time_limit = std::clamp(0.05 * opt_.time_limit, 2.0, 10.0);
      c.stop = Termination::never();
      report.solve_kind = "relaxation (after a stop)";
    } else {
      so.method = Method::Memetic;
      so.time_limit = std::max(1e-3, std::min(opt_.solve_time, overall_.remaining_seconds()));
      c.stop = overall_;
      report.solve_kind = "memetic";
    }
    // No cache: every candidate is a new cell. A K-arm cell's pairs are built dense only within
    // a share of the solve's time, else on demand (the same answers, at once).
    CacheOptions cache;
    if (cell.num_arms() > 2)
      cache.dense_build_budget = RelationOptions::kDenseBuildShare * so.time_limit;
    const LoadedCell relation = load_or_build_cell(cell, conflict_, cache);
    c.start = Clock::now();  // the solve's own time limit counts from here, as before K arms
    const double started = seconds_since(t0_);
    SolveResult solved = solve(cell, *relation.conflicts, so, c);
    report.solve.reset();  // a report holds a verified plan, or no solve
    if (!solved.has_plan()) return;
    report.solve = std::move(solved);
    for (const auto& [s, v] : report.solve->history)
      r_.history.push_back({started + s, &report == &r_.today ? "today" : "candidate", v});
  }

  // 2. The global stage, leaving time for the local stage and the final solve; its best layout.
  std::vector<double> global_stage() {
    const double search_time = std::max(0.0, overall_.remaining_seconds() - opt_.solve_time);
    if (log_ && search_time <= 0.0 && std::isfinite(opt_.time_limit))
      *log_ << "layout: warning: --time-limit leaves no time for the search after today's solve "
               "and the final one's reserve (2 x --solve-time)\n";
    const Termination global_stop =
        overall_ ||
        Termination::after_seconds(opt_.local_stage() ? search_time * 2.0 / 3.0 : search_time);
    GlobalOptions go;
    go.method = opt_.global_stage();
    go.evaluations = opt_.evaluations;
    go.seed = opt_.seed;
    const double global_start = seconds_since(t0_);
    r_.global = global_layout_search(proxy_, space_, go, global_stop);
    for (const auto& [s, v] : r_.global.history)
      r_.history.push_back({global_start + s, "global", v});
    if (log_)
      *log_ << "layout: " << to_string(go.method) << ": " << r_.global.evaluations
            << " evaluations (" << r_.global.feasible << " feasible"
            << (r_.global.rejected > 0
                    ? "; " + std::to_string(r_.global.rejected) + " refused by the reach check"
                    : std::string())
            << ") in " << r_.global.seconds << " s, best proxy "
            << proxy_.penalized(r_.global.best_value) << " s\n";
    return r_.global.best;
  }

  // 3. The local stage, from each start: layout with fixed sequences, then sequences with
  // fixed layout. The NLP is local, and the proxy's best basin need not be the NLP's: the
  // starts are the global stage's best layouts and today's. Sets `best` to the best layout
  // found and returns its busy time.
  double local_stage(std::vector<double>& best) {
    const Termination local_stop =
        overall_ ||
        Termination::after_seconds(std::max(0.0, overall_.remaining_seconds() - opt_.solve_time));
    std::vector<const GlobalResult::Candidate*> starts;
    const GlobalResult::Candidate* at_today = r_.global.first ? &*r_.global.first : nullptr;
    const int others = opt_.local_starts - (at_today ? 1 : 0);
    for (const GlobalResult::Candidate& c : r_.global.top)
      if (c.layout != space_.clamp(space_.today()) && static_cast<int>(starts.size()) < others)
        starts.push_back(&c);
    if (at_today) starts.push_back(at_today);
    double best_local = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < starts.size() && !local_stop.should_stop(); ++k) {
      std::vector<double> x = starts[k]->layout;
      const double current = local_from(static_cast<int>(k), *starts[k], x, local_stop);
      if (current < best_local) {
        best_local = current;
        best = x;
        note("local", current);
      }
    }
    return best_local;
  }

  // The rounds from one start (its layout in `x`, moved in place); returns the busy time.
  double local_from(int k, const GlobalResult::Candidate& start, std::vector<double>& x,
                    const Termination& stop) {
    Instance cell = apply_layout(today_, space_, x);
    std::vector<std::vector<int>> tours = start.value.tours;
    double current = tours_busy_time(cell, tours);
    const HeuristicResult first =
        solve_heuristic(relaxation_of(cell),
                        {derive_seed(opt_.seed, "layout tours"), opt_.sequence_iterations}, stop);
    if (first.evaluation.makespan < current) {
      tours = first.solution.tours;
      current = first.evaluation.makespan;
    }
    for (int round = 0; round < opt_.rounds && !stop.should_stop(); ++round) {
      LayoutRound lr;
      lr.start = k;
      lr.before = current;
      nlp_step(lr, tours, x, cell, current, stop);
      lr.after_nlp = current;
      const HeuristicResult h =
          solve_heuristic(relaxation_of(cell),
                          {derive_seed(opt_.seed, "layout round " + std::to_string(round)),
                           opt_.sequence_iterations},
                          stop);
      if (h.evaluation.makespan < current * (1.0 - 1e-12)) {
        tours = h.solution.tours;
        current = h.evaluation.makespan;
        lr.tours_replaced = true;
      }
      lr.after_sequence = current;
      if (log_)
        *log_ << "layout: start " << k + 1 << " round " << round + 1 << ": " << lr.before << " -> "
              << lr.after_nlp << " (" << (lr.nlp_accepted ? "NLP step kept" : "NLP step rejected")
              << ", " << lr.nlp.message << ") -> " << current << " s\n";
      const bool stalled = lr.before - current <= 1e-6 * lr.before;
      r_.rounds.push_back(std::move(lr));
      if (stalled) break;
    }
    return current;
  }

  // The NLP on the layout with the tours fixed; its step is kept only if the exact busy time
  // of the same tours drops, else halved (down to 1/16).
  void nlp_step(LayoutRound& lr, const std::vector<std::vector<int>>& tours, std::vector<double>& x,
                Instance& cell, double& current, const Termination& stop) {
    const FixedSequenceNlp nlp(today_, space_, tours, x);
    lr.nlp = opt_.local == LocalMethod::Ipopt ? solve_with_ipopt(nlp, {}, stop)
                                              : solve_with_slsqp(nlp, {}, stop);
    const std::vector<double> target = nlp.layout_of(lr.nlp.x);
    for (double step = 1.0; step >= 1.0 / 16.0 && !lr.nlp_accepted; step /= 2.0) {
      std::vector<double> y(x.size());
      for (std::size_t v = 0; v < y.size(); ++v) y[v] = x[v] + step * (target[v] - x[v]);
      y = space_.clamp(y);
      if (layout_violation(today_, space_, y) > 0.0) continue;
      try {
        Instance moved = apply_layout(today_, space_, y);
        if (unservable_tasks(moved) > 0) continue;
        const double busy = tours_busy_time(moved, tours);
        if (busy < current * (1.0 - 1e-12)) {
          x = y;
          current = busy;
          cell = std::move(moved);
          lr.nlp_accepted = true;
        }
      } catch (const InputError&) {
      }
    }
  }

  // 4. The chosen cell, verified with the same budget as today's (or briefly after a stop).
  void choose(std::vector<double> best, double best_proxy) {
    if (!r_.global.best_value.feasible && !r_.global.top.empty())  // feasible layouts exist
      best = r_.global.top.front().layout;
    r_.candidate.layout = best;
    r_.candidate.busy = best_proxy;
    // The proxy on the same terms as today's (the short, fixed-seed run), not the local stage's
    // re-sequenced tours, so that "proxy today -> new" measures the layout alone.
    // (Today's is known; another layout's is one more evaluation, cut short by a stop.)
    if (best == space_.today())
      r_.candidate.proxy = r_.today.proxy;
    else if (r_.global.feasible > 0)
      r_.candidate.proxy = proxy_.evaluate(best, overall_).value;
    if (r_.global.feasible == 0 && !overall_.should_stop())
      throw InputError("region", "none of the " + std::to_string(r_.global.evaluations) +
                                     " layouts tried in the region reaches every task with an "
                                     "allowed arm, keeps the bases apart and the homes clear: "
                                     "widen or move the region");
    if (best == space_.today() || r_.global.feasible == 0) {  // nothing better (or stopped)
      r_.candidate = r_.today;
    } else {
      const Instance cell = apply_layout(today_, space_, best, layout_name(today_.name()));
      const bool stopped = overall_.should_stop();
      if (log_)
        *log_ << "layout: solving the new cell" << (stopped ? " (briefly: stopped)" : "") << "\n";
      verified(cell, r_.candidate, stopped);
      r_.improved = r_.candidate.solve && (!r_.today.solve || r_.candidate.solve->makespan() <
                                                                  r_.today.solve->makespan());
      // Today's layout is kept unless beaten, if the region holds it; else the region's best
      // is the answer.
      r_.wrote_candidate = r_.candidate.solve && (r_.improved || !space_.contains(space_.today()));
      if (r_.wrote_candidate) r_.chosen.emplace(cell);
    }
    if (!r_.chosen) r_.chosen.emplace(today_);
  }

  const Instance& today_;
  const LayoutSpace& space_;
  const LayoutOptions& opt_;
  const ConflictOptions& conflict_;
  const Clock::time_point t0_;
  const Termination overall_;
  std::ostream* log_;
  LayoutProxy proxy_;
  LayoutResult r_;
};

}  // namespace

LayoutResult design_layout(const Instance& today, const LayoutSpace& space,
                           const LayoutOptions& options, const ConflictOptions& conflict,
                           const SolveControl& control) {
  options.validate();
  if (!today.return_home())
    throw InputError("return_home",
                     "duet layout needs closed tours (true): its proxy and its NLP are the "
                     "relaxation's tours");
  check_region_reach(today, space);
  return LayoutDesign(today, space, options, conflict, control).run();
}

namespace {
nlohmann::json cell_json(const LayoutSpace& space, const CellReport& c) {
  nlohmann::json j = {{"layout", space.values_json(c.layout)}, {"proxy", c.proxy}};
  if (std::isfinite(c.busy)) j["local_busy"] = c.busy;
  if (c.solve) {
    j["makespan"] = c.solve->makespan();
    j["lower_bound"] = c.solve->lower_bound ? nlohmann::json(*c.solve->lower_bound) : nullptr;
    j["gap"] = c.solve->gap() ? nlohmann::json(*c.solve->gap()) : nullptr;
    j["status"] = std::string(to_string(c.solve->status));
    j["solve"] = c.solve_kind;
  } else {
    j["makespan"] = nullptr;
  }
  return j;
}
}  // namespace

OptionTable layout_conflict_table(ConflictOptions& c) {
  return OptionTable("relation")
      .number("tolerance", c.tolerance_mm,
              "conflict tolerance in mm: shadows closer than this may count as conflicting", 0.0,
              1e6, true, false, "mm")
      .integer("threads", c.threads, "threads for building the relation (0: all cores)", 0, 4096);
}

OptionTable layout_region_table(LayoutRegionDefaults& d) {
  return OptionTable("region")
      .number("half_side", d.half_side_mm,
              "default region: each base (or the board's shift) within this many mm of today's",
              0.0, 1e6, false, false, "mm")
      .number("turn", d.turn_deg, "default region: mounting angles within +-this many degrees", 0.0,
              180.0, false, false, "deg")
      .number("board_turn", d.board_turn_deg,
              "default region: the board's angle within +-this many degrees", 0.0, 180.0, false,
              false, "deg");
}

nlohmann::json layout_json(const LayoutSpace& space, const LayoutResult& r) {
  nlohmann::json rounds = nlohmann::json::array();
  for (const LayoutRound& lr : r.rounds)
    rounds.push_back({{"start", lr.start},
                      {"before", lr.before},
                      {"after_nlp", lr.after_nlp},
                      {"after_sequence", lr.after_sequence},
                      {"nlp_accepted", lr.nlp_accepted},
                      {"tours_replaced", lr.tours_replaced},
                      {"nlp_status", std::string(to_string(lr.nlp.status))},
                      {"nlp_message", lr.nlp.message},
                      {"nlp_iterations", lr.nlp.iterations},
                      {"nlp_seconds", lr.nlp.seconds}});
  nlohmann::json history = nlohmann::json::array();
  for (const auto& p : r.history) history.push_back({p.seconds, p.series, p.value});
  nlohmann::json j = space.region_json();
  j["status"] = std::string(to_string(r.status));
  j["today"] = cell_json(space, r.today);
  j["new"] = cell_json(space, r.candidate);
  j["improved"] = r.improved;
  j["written"] = r.wrote_candidate ? "new" : "today";
  // Of the written cell against today's (0 when today's is written), and of the candidate.
  const CellReport& written = r.chosen_report();
  j["reduction"] = r.today.solve && written.solve
                       ? nlohmann::json(1.0 - written.solve->makespan() / r.today.solve->makespan())
                       : nlohmann::json(nullptr);
  j["candidate_reduction"] =
      r.today.solve && r.candidate.solve
          ? nlohmann::json(1.0 - r.candidate.solve->makespan() / r.today.solve->makespan())
          : nlohmann::json(nullptr);
  j["global"] = {{"method", to_string(r.global.method)}, {"evaluations", r.global.evaluations},
                 {"feasible", r.global.feasible},        {"rejected", r.global.rejected},
                 {"seconds", r.global.seconds},          {"grid_points", r.global.grid_points}};
  if (!r.global.box.empty()) {
    nlohmann::json box = nlohmann::json::object();
    for (std::size_t k = 0; k < r.global.box.size(); ++k)
      box[space.names()[k]] = {r.global.box[k].lo, r.global.box[k].hi};
    j["global"]["box"] = box;
  }
  j["rounds"] = rounds;
  j["history"] = history;
  j["seconds"] = r.seconds;
  return j;
}

}  // namespace duet
