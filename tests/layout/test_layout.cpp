// Cell layout design (papers/layout.md): the layout space, the fixed-sequence NLP and its
// derivatives, Ipopt against SLSQP, the global stage, and the driver's guarantees.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/rng.hpp"
#include "model/generators.hpp"
#include "model/relaxation.hpp"
#include "model/verify.hpp"
#include "solvers/bounds/heuristic.hpp"
#include "solvers/layout/design.hpp"
#include "solvers/layout/global.hpp"
#include "solvers/layout/local.hpp"
#include "solvers/layout/nlp.hpp"
#include "solvers/layout/proxy.hpp"
#include "tests/support.hpp"

using namespace duet;

namespace {

std::vector<std::vector<int>> relaxation_tours(const Instance& cell, long iterations = 300) {
  return solve_heuristic(relaxation_of(cell), {7, iterations}).solution.tours;
}

double max_travel_difference(const Instance& a, const Instance& b) {
  double worst = 0.0;
  for (int arm = 0; arm < a.num_arms(); ++arm) {
    if (a.nodes(arm).travel.size() != b.nodes(arm).travel.size()) return 1e300;
    for (std::size_t k = 0; k < a.nodes(arm).travel.size(); ++k)
      worst = std::max(worst, std::abs(a.nodes(arm).travel[k] - b.nodes(arm).travel[k]));
  }
  return worst;
}

// Central differences of every constraint against the analytic Jacobian, column by column.
double worst_jacobian_error(const FixedSequenceNlp& nlp, const std::vector<double>& x) {
  std::vector<double> values;
  nlp.jacobian(x, values);
  std::vector<double> dense(static_cast<std::size_t>(nlp.num_constraints() * nlp.num_variables()));
  for (std::size_t e = 0; e < values.size(); ++e)
    dense[static_cast<std::size_t>(nlp.jacobian_rows()[e] * nlp.num_variables() +
                                   nlp.jacobian_cols()[e])] += values[e];
  double worst = 0.0;
  const double h = 1e-6;
  for (int c = 0; c < nlp.num_variables(); ++c) {
    std::vector<double> up = x, down = x;
    up[c] += h;
    down[c] -= h;
    std::vector<double> gu, gd;
    nlp.constraints(up, gu);
    nlp.constraints(down, gd);
    for (int r = 0; r < nlp.num_constraints(); ++r) {
      const double fd = (gu[r] - gd[r]) / (2 * h);
      const double an = dense[static_cast<std::size_t>(r * nlp.num_variables() + c)];
      worst = std::max(worst, std::abs(fd - an) / std::max(1.0, std::abs(fd)));
    }
  }
  return worst;
}

}  // namespace

TEST_CASE("layout space: today's layout is the given cell; bases and board moves agree",
          "[layout][fast]") {
  const Instance today = paper102();
  const LayoutSpace bases(today, LayoutVary::Bases);
  REQUIRE(bases.size() == 6);
  CHECK(bases.contains(bases.today()));
  CHECK(apply_layout(today, bases, bases.today()).fingerprint() == today.fingerprint());
  // Default region: +-400 mm around each base, y not above 0 (the table is at y > 0).
  CHECK(bases.ranges()[0].lo == -700.0);
  CHECK(bases.ranges()[0].hi == 100.0);
  CHECK(bases.ranges()[1].lo == -400.0);
  CHECK(bases.ranges()[1].hi == 0.0);

  // Shifting both bases by -d is the same cell, seen from the arms, as shifting the board by
  // +d (paper102's homes are tool points, which move with their bases).
  const LayoutSpace board(today, LayoutVary::Board);
  std::vector<double> xb = bases.today();
  xb[0] += 8.0;
  xb[3] += 8.0;
  xb[1] -= 4.0;
  xb[4] -= 4.0;
  const Instance moved_bases = apply_layout(today, bases, xb);
  const Instance moved_board = apply_layout(today, board, {-8.0, 4.0, 0.0});
  CHECK(max_travel_difference(moved_bases, moved_board) < 1e-9);
  CHECK(max_travel_difference(moved_bases, today) > 1e-3);  // and not today's cell

  // A mount turns the arm's q1 limits and its tool-point home with it.
  std::vector<double> turned = bases.today();
  turned[2] = 30.0;
  const Instance t = apply_layout(today, bases, turned);
  CHECK(to_degrees(t.arm(0).limits[0].lo) == Approx(to_degrees(today.arm(0).limits[0].lo) + 30));
  CHECK(t.arm(0).home.q1 == Approx(today.arm(0).home.q1 + degrees(30).value()));
  CHECK(t.arm(0).home.q2 == Approx(today.arm(0).home.q2));
  CHECK((*t.home_point(0) - t.arm(0).base).norm() ==
        Approx((*today.home_point(0) - today.arm(0).base).norm()));
}

TEST_CASE("layout cells read back from their files exactly", "[layout][fast]") {
  // Found by duet layout on paper102: a mount added in radians wrote limits that read back as
  // other radians, so the written cell was not the cell solved.
  const Instance today = paper102();
  for (const LayoutVary vary : {LayoutVary::Bases, LayoutVary::Board}) {
    const LayoutSpace space(today, vary);
    Rng rng(5);
    int checked = 0;
    for (int k = 0; k < 60; ++k) {
      std::vector<double> x(space.size());
      for (int v = 0; v < space.size(); ++v)  // near today's layout, where most cells validate
        x[v] = space.today()[v] +
               rng.uniform(-0.05, 0.05) * (space.ranges()[v].hi - space.ranges()[v].lo);
      x = space.clamp(x);
      try {
        const Instance cell = apply_layout(today, space, x);
        CHECK(Instance::from_text(cell.to_json().dump()).fingerprint() == cell.fingerprint());
        ++checked;
      } catch (const InputError&) {  // a layout that reaches too little: not a cell
      }
    }
    CHECK(checked >= 20);
  }
}

TEST_CASE("layout spec: ranges, fixed variables and one-line errors naming the field",
          "[layout][fast]") {
  const Instance today = paper102();
  using nlohmann::json;
  const LayoutSpace s = LayoutSpace::from_spec(
      today, json::parse(R"({"vary": "bases", "region": {"A": {"x": [-350, -250],
        "mount_deg": [0, 0]}}})"),
      nullptr);
  CHECK(s.ranges()[0].lo == -350.0);
  CHECK(s.ranges()[2].fixed());
  CHECK(s.ranges()[3].lo == -100.0);  // B keeps the default
  auto error = [&](const char* text) {
    try {
      (void)LayoutSpace::from_spec(today, json::parse(text), nullptr);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK(error(R"({"region": {"A": {"x": [1, 0]}}})") == "region.A.x: lo must not exceed hi");
  CHECK(error(R"({"region": {"A": {"z": [1, 2]}}})") == "region.A.z: unknown field");
  CHECK(error(R"({"region": {"A": {"x": [1]}}})") == "region.A.x: expected [lo, hi]");
  CHECK(error(R"({"vary": "arms"})") == "vary: expected \"bases\" or \"board\"");
  CHECK(error(R"({"region": {"board": {"x": [0, 1]}}})") ==
        "region.board: given, but --vary is bases (it has no effect)");
  CHECK(error(R"({"region": {"A": {"mount_deg": [-400, 0]}}})") ==
        "region.A.mount_deg: must lie within [-360, 360]");
}

TEST_CASE("fixed-sequence NLP: analytic Jacobian matches finite differences", "[layout][fast]") {
  // Two arms, three in a row and four around a table (a separation row for each pair).
  for (const Instance& today : {paper102(), line_cell(3, 12, 1, 0.0), table_cell(4, 12, 1, 0.0)}) {
    const auto tours = relaxation_tours(today);
    for (const LayoutVary vary : {LayoutVary::Bases, LayoutVary::Board}) {
      INFO(today.name() << ", " << to_string(vary));
      const LayoutSpace space(today, vary);
      const FixedSequenceNlp nlp(today, space, tours, space.today());
      std::vector<double> x = nlp.start();
      CHECK(worst_jacobian_error(nlp, x) < 1e-5);
      // Away from the start too (the layout part moved, t and z as they are).
      for (int k = 0; k < space.size(); ++k) x[k] += 0.01 * (k % 2 ? 1 : -1);
      CHECK(worst_jacobian_error(nlp, x) < 1e-5);
      const int pairs = today.num_arms() * (today.num_arms() - 1) / 2;
      if (vary == LayoutVary::Bases) CHECK(space.size() == 3 * today.num_arms());
      int rows = 0;  // moves x 2 joints, one per arm, 2 per tour task, the pairs' separations
      for (const auto& tour : tours) {
        const int n = static_cast<int>(tour.size());
        rows += (n > 0 ? 2 * (n + 1) : 0) + 1 + 2 * n;
      }
      CHECK(nlp.num_constraints() == rows + (vary == LayoutVary::Bases ? pairs : 0));
    }
  }
}

TEST_CASE("fixed-sequence NLP: its angles are the moved cell's IK, homes included",
          "[layout][fast]") {
  // With a negligible smoothing, the NLP's busy time at a layout y is the tours' busy time in
  // apply_layout(y), whose angles come from duet::inverse: the same IK branch, the same 2 pi
  // multiples and the same mount semantics (a point home here, a joint home below).
  const Instance point_home = paper102();
  nlohmann::json j = point_home.to_json();
  j["arms"]["A"]["home"] = {{"joints_deg", {120.0, -90.0}}};
  const Instance joint_home = Instance::from_json(j);
  const Instance line = line_cell(3, 15, 2, 0.0), table = table_cell(4, 16, 2, 0.0);
  for (const Instance* today : {&point_home, &joint_home, &line, &table}) {
    const auto tours = relaxation_tours(*today);
    for (const LayoutVary vary : {LayoutVary::Bases, LayoutVary::Board}) {
      INFO(today->name() << ", " << to_string(vary)
                         << (today == &joint_home ? ", joint home" : ", point home"));
      const LayoutSpace space(*today, vary);
      const FixedSequenceNlp nlp(*today, space, tours, space.today(), 1e-9);
      CHECK(nlp_violation(nlp, nlp.start()) <= 1e-12);
      Rng rng(11);
      int compared = 0;
      for (int k = 0; k < 20; ++k) {
        std::vector<double> y = space.today();
        for (int v = 0; v < space.size(); ++v)
          y[v] += rng.uniform(-0.02, 0.02) * (space.ranges()[v].hi - space.ranges()[v].lo);
        y = space.clamp(y);
        try {
          const double exact = tours_busy_time(apply_layout(*today, space, y), tours);
          if (!std::isfinite(exact)) continue;  // a tour's task out of its arm's reach there
          std::vector<double> x = nlp.start();
          const std::vector<double> part = nlp.scaled(y);
          std::copy(part.begin(), part.end(), x.begin());
          CHECK(nlp.smoothed_busy(x) == Approx(exact).epsilon(1e-9));
          ++compared;
        } catch (const InputError&) {
        }
      }
      CHECK(compared >= 10);
    }
  }
  // The smoothed trapezoid is never below the true one and approaches it.
  const JointDynamics joint = point_home.arm(0).joints[1];
  for (double dq : {-2.0, -0.3, -1e-3, 0.0, 1e-5, 0.2, 1.7}) {
    const double t = joint_time(joint, Radians(dq)).value();
    const double s = smoothed_joint_time(joint, dq, 1e-4, nullptr);
    CHECK(s >= t - 1e-15);
    CHECK(s <= t + joint_time(joint, Radians(1e-4)).value() + 1e-12);
  }
}

TEST_CASE("fixed-sequence NLP: Ipopt and NLopt's SLSQP reach the same optimum", "[layout]") {
  // A small cell, so that SLSQP's dense algebra is quick; both start from today's layout.
  const Instance today = random_cell(8, 3, 0.0);
  const auto tours = relaxation_tours(today);
  for (const LayoutVary vary : {LayoutVary::Bases, LayoutVary::Board}) {
    INFO(to_string(vary));
    const LayoutSpace space(today, vary);
    const FixedSequenceNlp nlp(today, space, tours, space.today());
    const LocalNlpResult ip = solve_with_ipopt(nlp, {}, Termination::never());
    const LocalNlpResult sq = solve_with_slsqp(nlp, {}, Termination::never());
    INFO("ipopt " << ip.objective << " (" << ip.message << "), slsqp " << sq.objective << " ("
                  << sq.message << ")");
    CHECK(ip.status == SolveStatus::Optimal);
    CHECK(sq.status == SolveStatus::Optimal);
    CHECK(nlp_violation(nlp, ip.x) < 1e-6);
    CHECK(nlp_violation(nlp, sq.x) < 1e-6);
    CHECK(ip.objective < nlp.objective(nlp.start()));  // it moved
    // The same optimal value (the layout itself need not be unique: the faster arm's
    // variables are free within its constraints).
    CHECK(ip.objective == Approx(sq.objective).epsilon(1e-4));
  }
}

TEST_CASE("global stage: starts from today, never worse by the proxy, deterministic", "[layout]") {
  const Instance today = paper102();
  const LayoutSpace space(today, LayoutVary::Bases);
  const LayoutProxy proxy(today, space, {1, 100});
  for (const GlobalMethod m : {GlobalMethod::DirectL, GlobalMethod::Crs2, GlobalMethod::Grid,
                               GlobalMethod::ReachGrid, GlobalMethod::Random, GlobalMethod::None}) {
    INFO(to_string(m));
    GlobalOptions o;
    o.method = m;
    o.evaluations = 70;
    const GlobalResult a = global_layout_search(proxy, space, o, Termination::never());
    const GlobalResult b = global_layout_search(proxy, space, o, Termination::never());
    CHECK(a.evaluations <= 70);
    CHECK(a.best == b.best);
    REQUIRE(a.best_value.feasible);
    CHECK(a.best_value.value <= proxy.today_value());
    CHECK(space.contains(a.best));
    if (m == GlobalMethod::Grid) CHECK(a.grid_points == std::vector<int>(6, 2));  // 3 * 2^5 > 69
    if (m == GlobalMethod::None) CHECK(a.evaluations == 1);
    if (m == GlobalMethod::None) CHECK(a.best == space.today());
  }
}

TEST_CASE("global baselines: random and reach-grid spend the budget on reachable layouts",
          "[layout]") {
  // The plain grid's points lose some task's reach (issue "a baseline that cannot win"): on
  // paper102 only today's layout is feasible. The baselines skip the layouts the cheap reach
  // check refuses, so the same budget finds hundreds of feasible ones. Feasibility does not
  // depend on the proxy's iterations: a short proxy keeps the test cheap.
  const Instance today = paper102();
  const LayoutSpace space(today, LayoutVary::Bases);
  const LayoutProxy proxy(today, space, {1, 2});
  auto search = [&](GlobalMethod m, std::uint64_t seed, long evaluations = 600) {
    GlobalOptions o;
    o.method = m;
    o.seed = seed;
    o.evaluations = evaluations;
    return global_layout_search(proxy, space, o, Termination::never());
  };
  const GlobalResult grid = search(GlobalMethod::Grid, 1);
  CHECK(grid.evaluations == 487);
  CHECK(grid.feasible == 1);
  CHECK(grid.rejected == 0);

  const GlobalResult random = search(GlobalMethod::Random, 1);
  INFO("random: " << random.feasible << " feasible, " << random.rejected << " refused");
  CHECK(random.evaluations == 600);  // exactly the budget, today's included
  CHECK(random.feasible > 500);      // 600 measured: the reach check refused 900 draws
  CHECK(random.rejected > 0);
  // Deterministic for a seed (on a smaller budget, to stay cheap), another seed draws others.
  const GlobalResult a = search(GlobalMethod::Random, 1, 100),
                     b = search(GlobalMethod::Random, 1, 100);
  CHECK(a.evaluations == 100);
  CHECK(a.best == b.best);
  CHECK(a.feasible == b.feasible);
  CHECK(a.rejected == b.rejected);
  CHECK(search(GlobalMethod::Random, 2, 100).best != a.best);

  const GlobalResult reach = search(GlobalMethod::ReachGrid, 1);
  INFO("reach-grid: " << reach.feasible << " feasible of " << reach.evaluations);
  CHECK(reach.evaluations <= 600);
  CHECK(reach.evaluations > 400);  // 505 measured, all feasible: a 4 x 3^5 grid, 468 refused
  CHECK(reach.feasible > 400);
  double points = 1.0;
  for (int c : reach.grid_points) points *= c;
  CHECK(points - static_cast<double>(reach.rejected) ==
        static_cast<double>(reach.evaluations - 1));  // every point that passed, and today's
  for (const auto& c : reach.top) CHECK(space.contains(c.layout));
  // The reach box lies in the region and holds today's layout.
  REQUIRE(reach.box.size() == space.ranges().size());
  for (std::size_t k = 0; k < reach.box.size(); ++k) {
    CHECK(space.ranges()[k].lo <= reach.box[k].lo);
    CHECK(reach.box[k].hi <= space.ranges()[k].hi);
    CHECK(reach.box[k].contains(space.today()[k]));
  }
}

TEST_CASE("design_layout: the local stage alone starts from today's layout, never worse",
          "[layout]") {
  const Instance today = random_cell(14, 1, 0.3);
  const LayoutSpace space(today, LayoutVary::Bases);
  LayoutOptions o;
  o.global = GlobalMethod::None;
  o.solve_time = 1.0;
  o.rounds = 3;
  const LayoutResult r = design_layout(today, space, o, {});
  CHECK(r.global.method == GlobalMethod::None);
  CHECK(r.global.evaluations == 1);  // today's layout only
  REQUIRE_FALSE(r.rounds.empty());
  // One start, today's; its first round starts at most at today's proxy (the same tours, or
  // shorter ones from a longer heuristic run), and no round ends above its start.
  for (const LayoutRound& lr : r.rounds) {
    CHECK(lr.start == 0);
    CHECK(lr.after_sequence <= lr.before);
  }
  CHECK(r.rounds.front().before <= r.today.proxy * (1.0 + 1e-12));
  if (r.candidate.layout != space.today()) CHECK(r.candidate.busy <= r.rounds.front().before);
  REQUIRE(r.today.solve);
  REQUIRE(r.chosen_report().solve);
  CHECK(r.chosen_report().solve->makespan() <= r.today.solve->makespan());
}

TEST_CASE("layout options: stages that do not fit the method are errors naming the option",
          "[layout][fast]") {
  auto option_of = [](LayoutMethod method, GlobalMethod global, LocalMethod local) {
    LayoutOptions o;
    o.method = method;
    o.global = global;
    o.local = local;
    try {
      o.validate();
    } catch (const UsageError& e) {
      return e.option();
    }
    return std::string("no error");
  };
  using G = GlobalMethod;
  using L = LocalMethod;
  CHECK(option_of(LayoutMethod::Grid, G::DirectL, L::Ipopt) == "no error");
  CHECK(option_of(LayoutMethod::Grid, G::Grid, L::None) == "no error");
  CHECK(option_of(LayoutMethod::Grid, G::Random, L::Ipopt) == "--global");
  CHECK(option_of(LayoutMethod::Grid, G::DirectL, L::Slsqp) == "--local");
  CHECK(option_of(LayoutMethod::Nlopt, G::None, L::None) == "--local");
  CHECK(option_of(LayoutMethod::Nlopt, G::None, L::Ipopt) == "no error");
  CHECK(option_of(LayoutMethod::Nlopt, G::Random, L::None) == "no error");
  LayoutOptions o;
  o.global = G::ReachGrid;
  CHECK(o.to_json()["global"] == "reach-grid");
}

TEST_CASE("design_layout: an infeasible region is a one-line error naming the region",
          "[layout][fast]") {
  const Instance today = paper102();
  const nlohmann::json far = nlohmann::json::parse(
      R"({"region": {"A": {"x": [4000, 4100], "y": [0, 0]}, "B": {"x": [5000, 5100]}}})");
  const LayoutSpace space = LayoutSpace::from_spec(today, far, nullptr);
  LayoutOptions o;
  o.solve_time = 1;
  try {
    (void)design_layout(today, space, o, {});
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.field() == "region");
    CHECK(std::string(e.what()).find("beyond the reach of every allowed arm") != std::string::npos);
  }
}

TEST_CASE("design_layout: never worse than today's verified makespan; the cell validates",
          "[layout]") {
  for (const std::uint64_t seed : {1, 2}) {
    const Instance today = random_cell(14, seed, 0.3);
    const LayoutSpace space(today, LayoutVary::Bases);
    LayoutOptions o;
    o.evaluations = 60;
    o.solve_time = 1.0;
    o.rounds = 3;
    o.seed = seed;
    const LayoutResult r = design_layout(today, space, o, {});
    REQUIRE(r.today.solve);
    REQUIRE(r.chosen);
    const CellReport& chosen = r.chosen_report();
    REQUIRE(chosen.solve);
    CHECK(chosen.solve->makespan() <= r.today.solve->makespan());
    CHECK(r.wrote_candidate == r.improved);  // the default region holds today's layout
    // The written cell reads back as itself and its plan verifies there.
    const Instance back = Instance::from_text(r.chosen->to_json().dump());
    CHECK(back.fingerprint() == r.chosen->fingerprint());
    const ConflictRelation relation(back, {});
    CHECK(verify_schedule(back, relation, chosen.solve->file->plan, chosen.solve->file->schedule)
              .ok());
  }
}

TEST_CASE("design_layout places every arm of a K-arm cell; its plan verifies there", "[layout]") {
  for (const Instance& today : {line_cell(3, 14, 1, 0.0), table_cell(4, 14, 1, 0.0)}) {
    INFO(today.name());
    const LayoutSpace space(today, LayoutVary::Bases);
    REQUIRE(space.size() == 3 * today.num_arms());
    CHECK(space.names().back() == today.arm_name(today.num_arms() - 1) + ".mount_deg");
    LayoutOptions o;
    o.evaluations = 60;
    o.solve_time = 1.0;
    o.rounds = 1;
    o.local_starts = 1;
    const LayoutResult r = design_layout(today, space, o, {});
    CHECK(r.rounds.size() == 1);  // the local stage ran on K arms
    REQUIRE(r.today.solve);
    REQUIRE(r.chosen);
    const CellReport& chosen = r.chosen_report();
    REQUIRE(chosen.solve);
    CHECK(chosen.solve->makespan() <= r.today.solve->makespan());
    REQUIRE(r.chosen->num_arms() == today.num_arms());
    const Instance back = Instance::from_text(r.chosen->to_json().dump());
    CHECK(back.fingerprint() == r.chosen->fingerprint());
    const CellConflicts conflicts(back, ConflictOptions{});
    CHECK(verify_schedule(back, conflicts, chosen.solve->file->plan, chosen.solve->file->schedule)
              .ok());
    // Every arm may move: the region has a block per arm, by name.
    const nlohmann::json region = space.region_json()["region"];
    for (int a = 0; a < today.num_arms(); ++a) CHECK(region.contains(today.arm_name(a)));
  }
}

TEST_CASE("design_layout: a cell that cannot serve a task today gets a layout that can",
          "[layout]") {
  // Task 99 is A's only, and A can hold it only with its tool inside B's base disc: today's
  // cell validates but has no plan. Moving B's base away makes one.
  nlohmann::json j =
      nlohmann::json::parse(duet::test::read_text(duet::test::source_path("tests/data/tiny.json")));
  j["tasks"].push_back({{"id", 99}, {"x", 280.0}, {"y", 70.0}, {"arms", {"A"}}});
  const Instance today = Instance::from_json(j);
  REQUIRE(unservable_tasks(today) == 1);
  const LayoutSpace space(today, LayoutVary::Bases);
  const LayoutProxy proxy(today, space, {1, 100});
  CHECK_FALSE(std::isfinite(proxy.today_value()));
  LayoutOptions o;
  o.evaluations = 150;
  o.solve_time = 1.0;
  const LayoutResult r = design_layout(today, space, o, {});
  CHECK_FALSE(r.today.solve);
  REQUIRE(r.candidate.solve);
  CHECK(r.wrote_candidate);
  CHECK(unservable_tasks(*r.chosen) == 0);
}

TEST_CASE("design_layout: stopped before it starts, it answers with today's cell", "[layout]") {
  // Found by the SIGINT test: a stop before the global stage dropped even today's evaluation,
  // and the empty layout crashed the final step.
  const Instance today = random_cell(12, 4, 0.0);
  const LayoutSpace space(today, LayoutVary::Bases);
  LayoutOptions o;
  o.solve_time = 0.5;
  SolveControl control;
  control.stop = Termination([] { return StopReason::Interrupted; });
  const LayoutResult r = design_layout(today, space, o, {}, control);
  CHECK(r.status == SolveStatus::Interrupted);
  CHECK_FALSE(r.wrote_candidate);
  REQUIRE(r.chosen);
  CHECK(r.chosen->fingerprint() == today.fingerprint());
  CHECK(r.global.evaluations == 1);  // today's layout, always evaluated
}
