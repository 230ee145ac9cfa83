// Solving as a library call (solvers/pipeline): every method gives a verified plan, the same
// seed and limits give the same plan, limits and stops are honoured and reported, options are
// validated with errors naming the option; reproduce's tables agree with solve.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <sstream>

#include "core/errors.hpp"
#include "core/hash.hpp"
#include "model/generators.hpp"
#include "model/plan_file.hpp"
#include "model/verify.hpp"
#include "solvers/pipeline/reproduce.hpp"
#include "solvers/pipeline/solve.hpp"
#include "solvers/search/plan_timer.hpp"
#include "tests/pipeline/quick_solve.hpp"

using namespace duet;

namespace {

struct Cell {
  Instance instance;
  ConflictRelation relation;
  explicit Cell(Instance inst) : instance(std::move(inst)), relation(instance, {}) {}
};

const Cell& cell() {
  static const Cell c(random_cell(30, 5, 0.3));
  return c;
}

using test::no_progress;
using test::quick_solve;
using test::two_second_solve;

}  // namespace

TEST_CASE("solve: every method returns a verified plan of its timing kind", "[pipeline]") {
  const Cell& c = cell();
  double exact_ms = 0, paper_ms = 0, sync_ms = 0;
  for (const std::string& name : method_names()) {
    INFO(name);
    const SolveResult r =
        solve(c.instance, c.relation, quick_solve(method_from_string(name)), no_progress());
    CHECK(to_string(r.method) == name);
    CHECK(verify_schedule(c.instance, c.relation, r.file->plan, r.file->schedule).ok());
    CHECK_NOTHROW(validate_plan(c.instance, r.file->plan));
    CHECK(r.file->meta["method"] == name);
    CHECK(r.file->meta["settings"]["method"] == name);
    CHECK(std::isfinite(r.makespan()));
    CHECK_FALSE(r.phases.empty());
    const std::string expected_timing =
        name == "sync-ga" ? "sync" : (name == "paper" ? "paper-async" : "exact-async");
    CHECK(r.file->timing == expected_timing);
    if (name == "sync-ga") sync_ms = r.makespan();
    if (name == "paper") paper_ms = r.makespan();
    if (name == "exact") exact_ms = r.makespan();
    if (name == "memetic") {
      REQUIRE(r.search);
      CHECK(r.status == SolveStatus::IterationLimit);  // --children ended it
      CHECK(r.search->generations == 30);
      REQUIRE(r.lower_bound);
      CHECK(*r.lower_bound <= r.makespan() + 1e-9);  // a proven bound of every plan
      CHECK(r.search->operators.size() == 6);
      const nlohmann::json s = summary_json(r);
      CHECK(s["search"]["operators"].contains("ruin-and-recreate"));
      CHECK(s["gap"].get<double>() >= -1e-12);
    }
  }
  // The GA's N best plans, timed three ways (papers/model.md 4b-4d), in this order.
  CHECK(paper_ms <= sync_ms + 1e-9);
  CHECK(exact_ms <= paper_ms + 1e-9);
}

TEST_CASE("solve: the same seed and limits give the same plan file", "[pipeline]") {
  const Cell& c = cell();
  for (const Method m : {Method::Memetic, Method::Exact, Method::Relaxation}) {
    INFO(to_string(m));
    const SolveResult a = solve(c.instance, c.relation, quick_solve(m, 3), no_progress());
    const SolveResult b = solve(c.instance, c.relation, quick_solve(m, 3), no_progress());
    CHECK(plan_to_json(c.instance, *a.file) == plan_to_json(c.instance, *b.file));
  }
  // Another seed reaches the parts through derive_seed: the GA's stream changes.
  const SolveResult x =
      solve(c.instance, c.relation, quick_solve(Method::SyncGa, 1), no_progress());
  const SolveResult y =
      solve(c.instance, c.relation, quick_solve(Method::SyncGa, 2), no_progress());
  CHECK(x.file->meta["seed"] == 1);
  CHECK(y.file->meta["seed"] == 2);
  CHECK(derive_seed(1, "ga") != derive_seed(2, "ga"));
  CHECK(derive_seed(1, "ga") != derive_seed(1, "search"));
  CHECK(derive_seed(1, "ga") == derive_seed(1, "ga"));
}

TEST_CASE("solve: a time limit is honoured and reported, the best plan kept", "[pipeline]") {
  const Cell& c = cell();
  const SolveResult r = two_second_solve(c.instance, c.relation);
  CHECK(r.file->meta["settings"]["time_limit"] == 2.0);
}

TEST_CASE("solve: an interrupt stops the search and is reported as interrupted", "[pipeline]") {
  const Cell& c = cell();
  SolveOptions o = quick_solve(Method::Memetic);
  o.children = SolveOptions{}.children;
  o.time_limit = 60.0;
  SolveControl ctl;
  // Interrupted once the search phase has polled a while (the GA and the start ignore it).
  std::uint64_t polls = 0;
  ctl.stop =
      Termination([&polls] { return ++polls > 3000 ? StopReason::Interrupted : StopReason::None; });
  const auto t0 = std::chrono::steady_clock::now();
  const SolveResult r = solve(c.instance, c.relation, o, ctl);
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 30.0);
  CHECK(r.status == SolveStatus::Interrupted);
  CHECK(r.file->meta["status"] == "interrupted");
  CHECK(verify_schedule(c.instance, c.relation, r.file->plan, r.file->schedule).ok());
}

TEST_CASE("solve: memetic times the GA's best plan first; its history counts from the start",
          "[pipeline]") {
  const Cell& c = cell();
  const SolveResult r = solve(c.instance, c.relation, quick_solve(Method::Memetic), no_progress());
  REQUIRE(r.ga);
  REQUIRE_FALSE(r.history.empty());
  // The first point: the GA's best plan, timed exactly (never above its synchronized makespan),
  // as soon as the GA ended.
  const Plan ga_best = plan_of(c.instance, r.ga->best[0]);
  ExactPlanTimer timer(c.instance, c.relation);
  CHECK(r.history.front().second == Approx(timer.makespan(ga_best)).epsilon(1e-12));
  CHECK(r.history.front().second <= r.ga->makespans[0] + 1e-9);
  double before_bound = 0.0;  // load, ga, ga_timing
  for (const PhaseTime& p : r.phases) {
    if (p.phase == "bound") break;
    before_bound += p.seconds;
  }
  CHECK(r.history.front().first <= before_bound + 1e-6);
  for (std::size_t k = 1; k < r.history.size(); ++k) {
    CHECK(r.history[k].first >= r.history[k - 1].first);
    CHECK(r.history[k].second < r.history[k - 1].second);
  }
  CHECK(r.history.back().first <= r.seconds);
  CHECK(r.history.back().second == Approx(r.makespan()).epsilon(1e-12));
  CHECK(r.seconds_to_best == r.history.back().first);
}

TEST_CASE("solve: memetic stopped right after the GA returns the GA's best, timed exactly",
          "[pipeline]") {
  const Cell& c = cell();
  SolveOptions o = quick_solve(Method::Memetic);
  o.children = SolveOptions{}.children;
  o.time_limit = 60.0;
  // The interrupt comes with the GA's progress line: the bound, the start tours and the search
  // never run.
  std::ostringstream progress;
  SolveControl ctl;
  ctl.progress = &progress;
  ctl.stop = Termination([&progress] {
    return progress.str().find("sync-ga:") != std::string::npos ? StopReason::Interrupted
                                                                : StopReason::None;
  });
  const SolveResult r = solve(c.instance, c.relation, o, ctl);
  CHECK(r.status == SolveStatus::Interrupted);
  CHECK(r.file->meta["status"] == "interrupted");
  CHECK(r.file->timing == "exact-async");
  CHECK_FALSE(r.search);
  REQUIRE(r.ga);
  ExactPlanTimer timer(c.instance, c.relation);
  CHECK(r.file->plan == plan_of(c.instance, r.ga->best[0]));
  CHECK(r.makespan() == Approx(timer.makespan(r.file->plan)).epsilon(1e-12));
  CHECK(verify_schedule(c.instance, c.relation, r.file->plan, r.file->schedule).ok());
  REQUIRE(r.history.size() == 1);
  CHECK(r.history[0].second == r.makespan());
}

TEST_CASE("solve: options are validated with errors naming the option", "[pipeline]") {
  const Cell& c = cell();
  auto rejects = [&](SolveOptions o, const std::string& option) {
    INFO(option);
    try {
      (void)solve(c.instance, c.relation, o, no_progress());
      FAIL("accepted");
    } catch (const UsageError& e) {
      CHECK(e.option() == option);
    }
  };
  SolveOptions o = quick_solve(Method::SeedHeuristic);
  o.plans = 0;
  rejects(o, "--plans");
  o = quick_solve(Method::SyncGa);
  o.ga.population = 1;
  rejects(o, "--population");
  o = quick_solve(Method::Memetic);
  o.memetic.mutation_rate = 1.5;
  rejects(o, "--mutation-rate");
  o = quick_solve(Method::Memetic);
  o.time_limit = std::nan("");
  rejects(o, "--time-limit");
  // Parsing goes through the same table.
  SolveOptions p;
  auto tables = p.tables();
  auto& entries = tables[0].entries();
  auto method = std::find_if(entries.begin(), entries.end(),
                             [](const auto& e) { return e.name == "method"; });
  REQUIRE(method != entries.end());
  CHECK_THROWS_AS(method->parse("simulated-annealing"), UsageError);
  method->parse("exact");
  CHECK(p.method == Method::Exact);
  CHECK(p.non_defaults().size() == 1);
}

TEST_CASE("solve: relaxation needs closed tours; open paths solve without a bound", "[pipeline]") {
  nlohmann::json j = cell().instance.to_json();
  j["return_home"] = false;
  const Cell open(Instance::from_json(j));
  CHECK_THROWS_AS(
      solve(open.instance, open.relation, quick_solve(Method::Relaxation), no_progress()),
      UsageError);
  const SolveResult r =
      solve(open.instance, open.relation, quick_solve(Method::Memetic), no_progress());
  CHECK_FALSE(r.lower_bound);
  CHECK(verify_schedule(open.instance, open.relation, r.file->plan, r.file->schedule).ok());
}

TEST_CASE("reproduce: the tables agree with solve on the same GA plans", "[pipeline]") {
  const Cell& c = cell();
  ReproduceOptions o;
  o.plans = 6;
  o.ga = quick_solve(Method::Exact).ga;
  o.relaxation.iterations = 200;
  o.memetic = quick_solve(Method::Memetic).memetic;
  o.bound_time = 2.0;
  o.memetic_time = 1.0;
  const ReproduceResult r = reproduce(c.instance, c.relation, o, no_progress());
  REQUIRE(r.rows.size() == r.ga.best.size());
  for (const ReproduceRow& row : r.rows) {
    CHECK(row.paper <= row.sync + 1e-9);
    CHECK(row.exact <= row.paper + 1e-9);
    CHECK(r.bound.lower_bound <= row.exact + 1e-9);
  }
  // solve --method exact with the same GA keeps the same best exact timing.
  const SolveResult s = solve(c.instance, c.relation, quick_solve(Method::Exact), no_progress());
  CHECK(s.makespan() == Approx(r.rows[r.best_exact].exact).epsilon(1e-12));
  CHECK(r.bound.lower_bound <= r.memetic.makespan + 1e-9);
  // The bound that counts collisions is reported beside the relaxation's; the tables use the
  // better, which no plan undercuts.
  REQUIRE(r.collision);
  CHECK(r.lower_bound == std::max(r.bound.lower_bound, r.collision->bound));
  CHECK(r.lower_bound <= r.memetic.makespan + 1e-9);
  for (const PlanFile* f : {&r.best_sync, &r.best_paper_file, &r.best_exact_file, &r.best_memetic})
    CHECK(verify_schedule(c.instance, c.relation, f->plan, f->schedule).ok());
  const std::string md = reproduction_markdown(c.instance, r, o, "duet reproduce x");
  CHECK(md.find("### Table 3") != std::string::npos);
  CHECK(md.find("proven lower bound counting collisions") != std::string::npos);
  CHECK(reproduction_csv(r).find("ga_rank,") == 0);
}

TEST_CASE(
    "solve: a stop before any plan exists is an outcome without a plan, with the stop's status",
    "[pipeline]") {
  // The GA's first plan used to be built however long it took (minutes on a large cell);
  // now the solve's own limit, or a signal, abandons it.
  const Cell& c = cell();
  for (const Method m : {Method::SyncGa, Method::SeedHeuristic, Method::Exact, Method::Memetic}) {
    INFO(to_string(m));
    for (const StopReason reason : {StopReason::TimeLimit, StopReason::Interrupted}) {
      SolveOptions o = quick_solve(m);
      o.time_limit = 0.5;
      SolveControl ctl;
      ctl.stop = Termination([reason] { return reason; });
      const SolveResult r = solve(c.instance, c.relation, o, ctl);
      CHECK_FALSE(r.has_plan());
      if (reason == StopReason::TimeLimit) {
        CHECK(r.status == SolveStatus::TimeLimit);
        CHECK(r.message == "no plan found within the time limit of 0.5 s");
      } else {
        CHECK(r.status == SolveStatus::Interrupted);
        CHECK(r.message == "no plan found before the interrupt");
      }
      // The summary says the same: a status, no makespan, the reason.
      const nlohmann::json j = summary_json(r);
      CHECK(j["status"] == std::string(to_string(r.status)));
      CHECK(j["makespan"].is_null());
      CHECK(j["error"] == r.message);
    }
  }
}
