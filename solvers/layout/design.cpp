#include "solvers/layout/design.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <ostream>
#include <sstream>

#include "model/hash.hpp"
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
    for (int a = 0; a < kLayoutArms && !possible; ++a) {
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

LayoutResult design_layout(const Instance& today, const LayoutSpace& space,
                           const LayoutOptions& options, const ConflictOptions& conflict,
                           const SolveControl& control) {
  options.validate();
  if (!today.return_home())
    throw InputError("return_home",
                     "duet layout needs closed tours (true): its proxy and its NLP are the "
                     "relaxation's tours");
  const Clock::time_point t0 = control.start;
  // after_seconds takes +inf (no limit) as "never"; the clock started at control.start.
  const Termination overall =
      control.stop || Termination::after_seconds(options.time_limit - seconds_since(t0));
  std::ostream* log = control.progress;
  LayoutResult r;
  auto note = [&](const std::string& series, double value) {
    r.history.push_back({seconds_since(t0), series, value});
  };

  // A verified solve of `cell` (a fresh relation; the stop applies).
  auto verified = [&](const Instance& cell, CellReport& report, bool after_stop) {
    const ConflictRelation relation(cell, conflict);
    SolveOptions so;
    so.seed = options.seed;
    SolveControl c;
    c.start = Clock::now();
    if (after_stop) {  // a short, exact timing of one relaxation run: seconds, not minutes
      so.method = Method::Relaxation;
      so.relaxation.runs = 1;
      so.relaxation.iterations = options.sequence_iterations;
      // Bounded, as the stop asked for an answer soon; a second signal cannot cut it short.
      so.time_limit = std::clamp(0.05 * options.time_limit, 2.0, 10.0);
      c.stop = Termination::never();
      report.solve_kind = "relaxation (after a stop)";
    } else {
      so.method = Method::Memetic;
      so.time_limit = std::max(1e-3, std::min(options.solve_time, overall.remaining_seconds()));
      c.stop = overall;
      report.solve_kind = "memetic";
    }
    const double started = seconds_since(t0);
    SolveResult solved = solve(cell, relation, so, c);
    report.solve.reset();  // a report holds a verified plan, or no solve
    if (!solved.has_plan()) return;
    report.solve = std::move(solved);
    for (const auto& [s, v] : report.solve->history)
      r.history.push_back({started + s, &report == &r.today ? "today" : "candidate", v});
  };

  check_region_reach(today, space);

  // 1. Today's cell: the incumbent.
  LayoutProxy proxy(today, space, {options.seed, options.proxy_iterations}, overall);
  r.today.layout = space.today();
  r.today.proxy = proxy.today_value();
  if (log) *log << "layout: today's proxy " << r.today.proxy << " s; solving today's cell\n";
  verified(today, r.today, false);
  if (log && r.today.solve)
    *log << "layout: today's cell: makespan " << r.today.solve->makespan() << " s\n";

  // 2. Global stage, leaving time for the local stage and the final solve.
  const double search_time = std::max(0.0, overall.remaining_seconds() - options.solve_time);
  if (log && search_time <= 0.0 && std::isfinite(options.time_limit))
    *log << "layout: warning: --time-limit leaves no time for the search after today's solve "
            "and the final one's reserve (2 x --solve-time)\n";
  const Termination global_stop =
      overall ||
      Termination::after_seconds(options.local_stage() ? search_time * 2.0 / 3.0 : search_time);
  GlobalOptions go;
  go.method = options.global_stage();
  go.evaluations = options.evaluations;
  go.seed = options.seed;
  const double global_start = seconds_since(t0);
  r.global = global_layout_search(proxy, space, go, global_stop);
  for (const auto& [s, v] : r.global.history) r.history.push_back({global_start + s, "global", v});
  if (log)
    *log << "layout: " << to_string(go.method) << ": " << r.global.evaluations << " evaluations ("
         << r.global.feasible << " feasible"
         << (r.global.rejected > 0
                 ? "; " + std::to_string(r.global.rejected) + " refused by the reach check"
                 : std::string())
         << ") in " << r.global.seconds << " s, best proxy " << proxy.penalized(r.global.best_value)
         << " s\n";
  std::vector<double> best = r.global.best;
  double best_proxy = std::numeric_limits<double>::infinity();  // the local stage's busy time

  // 3. Local stage, from each start: layout with fixed sequences, then sequences with fixed
  // layout. The NLP is local, and the proxy's best basin need not be the NLP's: the starts are
  // the global stage's best layouts and today's.
  if (options.local_stage() && r.global.best_value.feasible && !overall.should_stop()) {
    const Termination local_stop =
        overall ||
        Termination::after_seconds(std::max(0.0, overall.remaining_seconds() - options.solve_time));
    std::vector<const GlobalResult::Candidate*> starts;
    const GlobalResult::Candidate* at_today = r.global.first ? &*r.global.first : nullptr;
    const int others = options.local_starts - (at_today ? 1 : 0);
    for (const GlobalResult::Candidate& c : r.global.top)
      if (c.layout != space.clamp(space.today()) && static_cast<int>(starts.size()) < others)
        starts.push_back(&c);
    if (at_today) starts.push_back(at_today);
    double best_local = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < starts.size() && !local_stop.should_stop(); ++k) {
      std::vector<double> x = starts[k]->layout;
      Instance cell = apply_layout(today, space, x);
      std::vector<std::vector<int>> tours = starts[k]->value.tours;
      double current = tours_busy_time(cell, tours);
      const HeuristicResult first = solve_heuristic(
          relaxation_of(cell),
          {derive_seed(options.seed, "layout tours"), options.sequence_iterations}, local_stop);
      if (first.evaluation.makespan < current) {
        tours = first.solution.tours;
        current = first.evaluation.makespan;
      }
      for (int round = 0; round < options.rounds && !local_stop.should_stop(); ++round) {
        LayoutRound lr;
        lr.start = static_cast<int>(k);
        lr.before = current;
        const FixedSequenceNlp nlp(today, space, tours, x);
        lr.nlp = options.local == LocalMethod::Ipopt ? solve_with_ipopt(nlp, {}, local_stop)
                                                     : solve_with_slsqp(nlp, {}, local_stop);
        const std::vector<double> target = nlp.layout_of(lr.nlp.x);
        // Keep the step only if the exact busy time of the same tours drops; else halve it.
        for (double step = 1.0; step >= 1.0 / 16.0 && !lr.nlp_accepted; step /= 2.0) {
          std::vector<double> y(x.size());
          for (std::size_t v = 0; v < y.size(); ++v) y[v] = x[v] + step * (target[v] - x[v]);
          y = space.clamp(y);
          if (layout_violation(today, space, y) > 0.0) continue;
          try {
            Instance moved = apply_layout(today, space, y);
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
        lr.after_nlp = current;
        const HeuristicResult h =
            solve_heuristic(relaxation_of(cell),
                            {derive_seed(options.seed, "layout round " + std::to_string(round)),
                             options.sequence_iterations},
                            local_stop);
        if (h.evaluation.makespan < current * (1.0 - 1e-12)) {
          tours = h.solution.tours;
          current = h.evaluation.makespan;
          lr.tours_replaced = true;
        }
        lr.after_sequence = current;
        if (log)
          *log << "layout: start " << k + 1 << " round " << round + 1 << ": " << lr.before << " -> "
               << lr.after_nlp << " (" << (lr.nlp_accepted ? "NLP step kept" : "NLP step rejected")
               << ", " << lr.nlp.message << ") -> " << current << " s\n";
        const bool stalled = lr.before - current <= 1e-6 * lr.before;
        r.rounds.push_back(std::move(lr));
        if (stalled) break;
      }
      if (current < best_local) {
        best_local = current;
        best = x;
        note("local", current);
      }
    }
    best_proxy = best_local;
  }

  // 4. The chosen cell, verified with the same budget as today's (or briefly after a stop).
  if (!r.global.best_value.feasible && !r.global.top.empty())  // feasible layouts exist
    best = r.global.top.front().layout;
  r.candidate.layout = best;
  r.candidate.busy = best_proxy;
  // The proxy on the same terms as today's (the short, fixed-seed run), not the local stage's
  // re-sequenced tours, so that "proxy today -> new" measures the layout alone.
  // (Today's is known; another layout's is one more evaluation, cut short by a stop.)
  if (best == space.today())
    r.candidate.proxy = r.today.proxy;
  else if (r.global.feasible > 0)
    r.candidate.proxy = proxy.evaluate(best, overall).value;
  if (r.global.feasible == 0 && !overall.should_stop())
    throw InputError("region", "none of the " + std::to_string(r.global.evaluations) +
                                   " layouts tried in the region reaches every task with an "
                                   "allowed arm, keeps the bases apart and the homes clear: "
                                   "widen or move the region");
  if (best == space.today() || r.global.feasible == 0) {  // nothing better (or stopped first)
    r.candidate = r.today;
  } else {
    const Instance cell = apply_layout(today, space, best, layout_name(today.name()));
    const bool stopped = overall.should_stop();
    if (log)
      *log << "layout: solving the new cell" << (stopped ? " (briefly: stopped)" : "") << "\n";
    verified(cell, r.candidate, stopped);
    r.improved = r.candidate.solve &&
                 (!r.today.solve || r.candidate.solve->makespan() < r.today.solve->makespan());
    // Today's layout is kept unless beaten, if the region holds it; else the region's best
    // is the answer.
    r.wrote_candidate = r.candidate.solve && (r.improved || !space.contains(space.today()));
    if (r.wrote_candidate) r.chosen.emplace(cell);
  }
  if (!r.chosen) r.chosen.emplace(today);
  r.status = overall.status_if_stopped(SolveStatus::Feasible);
  r.seconds = seconds_since(t0);
  return r;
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
