#pragma once
// The global stage of the layout search: the proxy (proxy.hpp) minimized over the whole
// mounting region by an NLopt derivative-free global method (DIRECT-L, CRS2 with local
// mutation, or ISRES; constraints through the proxy's penalty), or by a baseline with (at
// most) the same number of evaluations (papers/layout.md section 4):
//   grid:       a plain grid over the whole box (its points mostly lose some task's reach);
//   reach-grid: the finest grid over the reach box whose points that pass the reach check
//               (layout_reaches, cheap, no evaluation) fit the budget: those points;
//   random:     uniform draws over the reach box, each draw that fails the reach check
//               refused before the proxy (not an evaluation), until the budget is spent;
// The reach box: per free axis, the range of values at which today's layout with only that
// variable changed passes the reach check (over the whole box it passes rarely).
//   none:       today's layout alone (the local stage's ablation).
// All start with today's layout (or the region's nearest point to it), so none returns worse
// than that by the proxy. Deterministic: DIRECT-L and the grids have no randomness; random
// uses duet's Rng, CRS2 and ISRES NLopt's generator, seeded from `seed` before each run.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/status.hpp"
#include "core/termination.hpp"
#include "solvers/layout/layout.hpp"
#include "solvers/layout/proxy.hpp"

namespace duet {

enum class GlobalMethod { DirectL, Crs2, Isres, Grid, ReachGrid, Random, None };
const char* to_string(GlobalMethod m);

struct GlobalOptions {
  GlobalMethod method = GlobalMethod::DirectL;
  long evaluations = 600;  // proxy evaluations in all, today's included
  std::uint64_t seed = 1;
};

struct GlobalResult {
  GlobalMethod method = GlobalMethod::DirectL;
  std::vector<double> best;  // layout (user units)
  ProxyValue best_value;
  // The best feasible layouts, distinct, best first (at most kTop).
  struct Candidate {
    std::vector<double> layout;
    ProxyValue value;
  };
  static constexpr std::size_t kTop = 8;
  std::vector<Candidate> top;
  std::optional<Candidate> first;  // today's layout (nearest point of the region), if feasible
  long evaluations = 0;
  long feasible = 0;  // evaluations at feasible layouts
  long rejected = 0;  // reach-grid, random: layouts the reach check refused (not evaluations)
  double seconds = 0.0;
  // (seconds since the stage began, best penalized proxy) at each improvement.
  std::vector<std::pair<double, double>> history;
  SolveStatus status = SolveStatus::Feasible;  // TimeLimit / Interrupted when `stop` cut it
  std::vector<int> grid_points;                // grids only: points per free axis
  std::vector<LayoutRange> box;  // reach-grid, random: the reach box (user units, every variable)
};

GlobalResult global_layout_search(const LayoutProxy& proxy, const LayoutSpace& space,
                                  const GlobalOptions& options, const Termination& stop);

}  // namespace duet
