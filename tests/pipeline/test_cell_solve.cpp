// Solving a cell of three or more arms as a library call, `solve(instance, CellConflicts, ...)`
// (solvers/pipeline/solve.cpp, the one lane), not only through the binary: both K-arm methods give
// plans the independent verifier accepts, with a proven bound below them; the same seed gives the
// same plan file; the seed's two-arm methods and open paths are refused with one line naming the
// option; a time limit and a stop before any plan are honoured and reported.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>

#include "core/errors.hpp"
#include "model/generators.hpp"
#include "model/plan_file.hpp"
#include "model/verify.hpp"
#include "solvers/pipeline/solve.hpp"
#include "tests/pipeline/quick_solve.hpp"

using namespace duet;

namespace {

struct KCell {
  Instance instance;
  CellConflicts conflicts;
  explicit KCell(Instance inst)
      : instance(std::move(inst)), conflicts(instance, ConflictOptions{}) {}
};

// Three arms in a row, 36 tasks, a quarter of them reachable by one arm only.
const KCell& line3() {
  static const KCell c(line_cell(3, 36, 1, 0.25));
  return c;
}

using test::no_progress;
using test::quick_solve;
using test::two_second_solve;

}  // namespace

TEST_CASE("cell solve: memetic and relaxation give verified K-arm plans below a proven bound",
          "[pipeline][cells]") {
  const KCell& c = line3();
  REQUIRE(c.instance.num_arms() == 3);
  for (const Method m : {Method::Relaxation, Method::Memetic}) {
    INFO(to_string(m));
    const SolveResult r = solve(c.instance, c.conflicts, quick_solve(m), no_progress());
    CHECK(r.method == m);
    const VerifyReport v = verify_schedule(c.instance, c.conflicts, r.file->plan, r.file->schedule);
    INFO((v.ok() ? std::string("valid") : v.errors.front()));
    CHECK(v.ok());
    CHECK_NOTHROW(validate_plan(c.instance, r.file->plan));
    REQUIRE(r.file->plan.tasks.size() == 3);
    CHECK(std::isfinite(r.makespan()));
    // exact-async only for a timing the branch and bound proved optimal.
    CHECK((r.file->timing == "exact-async" || r.file->timing == "branch-and-bound"));
    CHECK(r.file->meta["method"] == std::string(to_string(m)));
    // The timing's own bound (every pair's diagram optimum) is below the makespan.
    REQUIRE(r.file->meta.contains("timing_lower_bound"));
    CHECK(r.file->meta["timing_lower_bound"].get<double>() <= r.makespan() + 1e-9);
    if (m == Method::Memetic) {
      REQUIRE(r.search);
      REQUIRE(r.lower_bound);  // the K-vehicle relaxation's proven bound
      CHECK(*r.lower_bound > 0);
      CHECK(*r.lower_bound <= r.makespan() + 1e-9);
      REQUIRE(r.gap());
      CHECK(*r.gap() >= -1e-12);
    }
  }
}

TEST_CASE("cell solve: the same seed gives the same plan file", "[pipeline][cells]") {
  const KCell& c = line3();
  for (const Method m : {Method::Relaxation, Method::Memetic}) {
    INFO(to_string(m));
    const SolveResult a = solve(c.instance, c.conflicts, quick_solve(m, 4), no_progress());
    const SolveResult b = solve(c.instance, c.conflicts, quick_solve(m, 4), no_progress());
    CHECK(plan_to_json(c.instance, *a.file) == plan_to_json(c.instance, *b.file));
  }
}

TEST_CASE("cell solve: the seed's two-arm methods refuse K arms in one line naming --method",
          "[pipeline][cells]") {
  const KCell& c = line3();
  for (const Method m : {Method::SyncGa, Method::SeedHeuristic, Method::Exact}) {
    INFO(to_string(m));
    for (int way = 0; way < 2; ++way) {
      try {
        if (way == 0)
          check_method_applies(c.instance, m);
        else
          (void)solve(c.instance, c.conflicts, quick_solve(m), no_progress());
        FAIL("accepted");
      } catch (const UsageError& e) {
        CHECK(e.option() == "--method");
        const std::string what = e.what();
        CHECK(what.find('\n') == std::string::npos);
        CHECK(what.find(std::string(to_string(m))) != std::string::npos);
        CHECK(what.find("3 arms") != std::string::npos);
        // The spec says why the method stops at two arms, and the refusal quotes it.
        REQUIRE_FALSE(method_spec(m).arms_reason.empty());
        CHECK(what.find(std::string(method_spec(m).arms_reason)) != std::string::npos);
      }
    }
  }
  CHECK_NOTHROW(check_method_applies(c.instance, Method::Memetic));
  CHECK_NOTHROW(check_method_applies(c.instance, Method::Relaxation));
}

TEST_CASE("cell solve: open paths are refused, the K-arm methods starting from closed tours",
          "[pipeline][cells]") {
  nlohmann::json j = line3().instance.to_json();
  j["return_home"] = false;
  const KCell open(Instance::from_json(j));
  for (const Method m : {Method::Relaxation, Method::Memetic}) {
    INFO(to_string(m));
    try {
      (void)solve(open.instance, open.conflicts, quick_solve(m), no_progress());
      FAIL("accepted");
    } catch (const UsageError& e) {
      CHECK(e.option() == "--method");
      CHECK(std::string(e.what()).find("return_home") != std::string::npos);
    }
  }
}

TEST_CASE("cell solve: a time limit is honoured, a stop before any plan is an outcome without one",
          "[pipeline][cells]") {
  const KCell& c = line3();
  (void)two_second_solve(c.instance, c.conflicts);

  for (const Method m : {Method::Relaxation, Method::Memetic}) {
    INFO(to_string(m));
    SolveControl ctl;
    ctl.stop = Termination([] { return StopReason::Interrupted; });
    const SolveResult none = solve(c.instance, c.conflicts, quick_solve(m), ctl);
    CHECK_FALSE(none.has_plan());
    CHECK(none.status == SolveStatus::Interrupted);
    CHECK(none.message == "no plan found before the interrupt");
    CHECK(std::isinf(none.makespan()));
    CHECK_FALSE(none.gap());
  }
}
