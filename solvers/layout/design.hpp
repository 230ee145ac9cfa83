#pragma once
// Cell layout design as one library call (papers/layout.md): where to mount the two arms (or
// where to put the work board) for the shortest cycle.
//
//   1. today's cell: the memetic solve (verified makespan, proven bound): the incumbent;
//   2. global stage (global.hpp): the proxy over the region, NLopt or a baseline (grid,
//      reach-grid, random), or none (today's layout alone);
//   3. local stage (nlp.hpp, local.hpp), nlopt method only: from each of `local_starts`
//      layouts (the global stage's best ones and today's), alternate "layout with fixed sequences"
//      (Ipopt or SLSQP on the NLP; a step is kept only if the tours' exact busy time drops, halving
//      it back towards the start up to 4 times) and "sequences with fixed layout" (the relaxation's
//      heuristic tours on the new cell, kept only if shorter) until a round gains less than 1e-6
//      relative, or `rounds`; the start that ends with the shortest tours wins;
//   4. the chosen cell: the memetic solve with the same budget as today's. When the region
//      holds today's layout, the written cell is the one with the shorter verified makespan:
//      a new layout never replaces today's unless its plan is verified faster. Otherwise the
//      region's best is written.
// Errors: InputError("region", ...) when a task is out of every allowed arm's reach from the
// whole region (checked before any solve), or when no layout the global stage tried is
// feasible.
// Anytime: on a stop (time limit, SIGINT) before step 4, the best layout so far is verified by
// a short relaxation solve (one heuristic run, timed exactly) instead. Algorithms never change
// the instance; the chosen cell is a new Instance made by apply_layout.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/options.hpp"
#include "model/conflict.hpp"
#include "model/instance.hpp"
#include "solvers/layout/global.hpp"
#include "solvers/layout/layout.hpp"
#include "solvers/layout/local.hpp"
#include "solvers/pipeline/solve.hpp"

namespace duet {

enum class LayoutMethod { Nlopt, Grid };
enum class LocalMethod { Ipopt, Slsqp, None };

struct LayoutOptions {
  // nlopt: the stages `global` and `local`; grid: the plain grid alone (global grid, local
  // none, as before the baselines; the others then must keep their defaults).
  LayoutMethod method = LayoutMethod::Nlopt;
  GlobalMethod global = GlobalMethod::DirectL;
  LocalMethod local = LocalMethod::Ipopt;
  long evaluations = 600;           // proxy evaluations of the global stage
  long proxy_iterations = 200;      // heuristic iterations of one proxy evaluation
  long sequence_iterations = 2000;  // heuristic iterations when re-sequencing (local stage)
  int rounds = 8;                   // alternations of the local stage, per start
  int local_starts = 3;             // local stage starts (the global stage\'s best, today's)
  double solve_time = 60.0;         // s, each verified memetic solve (today's, the new cell's)
  double time_limit = 290.0;        // s, everything
  std::uint64_t seed = 1;

  OptionTable table();
  void validate() const;  // ranges, and stages that fit the method (UsageError naming one)
  [[nodiscard]] GlobalMethod global_stage() const {
    return method == LayoutMethod::Grid ? GlobalMethod::Grid : global;
  }
  [[nodiscard]] bool local_stage() const {
    return method == LayoutMethod::Nlopt && local != LocalMethod::None;
  }
  [[nodiscard]] std::vector<std::string> non_defaults() const;
  [[nodiscard]] nlohmann::json to_json() const;
};

struct LayoutRound {
  int start = 0;           // which local start (0: the global stage's best)
  double before = 0.0;     // the tours' busy time at the round's start
  double after_nlp = 0.0;  // after the fixed-sequence NLP step (the start when rejected)
  double after_sequence = 0.0;
  bool nlp_accepted = false;
  bool tours_replaced = false;
  LocalNlpResult nlp;
};

struct CellReport {
  std::vector<double> layout;
  double proxy = 0.0;  // the proxy there (the short, fixed-seed relaxation heuristic run)
  // The local stage's value: the busy time of its final tours (longer heuristic runs and NLP
  // steps); +inf where no local stage ran.
  double busy = std::numeric_limits<double>::infinity();
  std::optional<SolveResult> solve;  // verified; empty when no plan was found
  std::string solve_kind;            // "memetic" or "relaxation (after a stop)"
};

struct LayoutResult {
  SolveStatus status = SolveStatus::Feasible;  // TimeLimit / Interrupted when cut short
  CellReport today;
  CellReport candidate;          // the search's best layout, verified
  bool improved = false;         // the candidate's verified makespan beats today's
  bool wrote_candidate = false;  // chosen is the candidate (improved, or today's layout lies
                                 // outside the region), else today's cell
  std::optional<Instance> chosen;
  GlobalResult global;
  std::vector<LayoutRound> rounds;
  // (seconds since the start, stage, value): the proxy's improvements ("global": the short
  // heuristic's penalized value; "local": the fixed tours' busy time) and the verified
  // makespans of both solves over time ("today", "candidate").
  struct Point {
    double seconds;
    std::string series;
    double value;
  };
  std::vector<Point> history;
  double seconds = 0.0;
  [[nodiscard]] const CellReport& chosen_report() const {
    return wrote_candidate ? candidate : today;
  }
};

LayoutResult design_layout(const Instance& today, const LayoutSpace& space,
                           const LayoutOptions& options, const ConflictOptions& conflict,
                           const SolveControl& control = {});

// The options of a layout run besides LayoutOptions: the relation's (the layout builds each
// cell's relation itself) and the default region's.
OptionTable layout_conflict_table(ConflictOptions& c);
OptionTable layout_region_table(LayoutRegionDefaults& d);

// The report of `duet layout --json`.
nlohmann::json layout_json(const LayoutSpace& space, const LayoutResult& result);

}  // namespace duet
