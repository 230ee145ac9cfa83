// Late acceptance: the threshold is the worse of the current cost and the cost recorded
// `length` steps before; candidates no worse than it are accepted.
#include <catch2/catch.hpp>

#include <stdexcept>

#include "solvers/search/late_acceptance.hpp"
#include "solvers/search/memetic.hpp"

using namespace duet;

namespace {

bool same(const Cost& x, const Cost& y) {
  return x.makespan == y.makespan && x.busy == y.busy;
}

}  // namespace

TEST_CASE("late acceptance: accepts no worse than the threshold, remembers length steps",
          "[search][fast]") {
  constexpr double eps = 1e-12;
  SECTION("cost order: makespan first, busy time between ties") {
    CHECK(better({9, 100}, {10, 0}, eps));
    CHECK(better({10, 19}, {10, 20}, eps));
    CHECK_FALSE(better({10, 20}, {10, 20}, eps));
    CHECK_FALSE(better({10 - 1e-13, 20}, {10, 20}, eps));  // within epsilon: a tie
    CHECK_FALSE(better({10, 21}, {10, 20}, eps));
    CHECK_FALSE(better({11, 0}, {10, 20}, eps));
  }
  SECTION("at the start every slot holds the start cost") {
    const LateAcceptance late(3, {10, 20}, eps);
    const Cost thr = late.threshold(0, {10, 20});
    CHECK(same(thr, {10, 20}));
    CHECK(late.accepts({9, 100}, thr));
    CHECK(late.accepts({10, 19}, thr));
    CHECK(late.accepts({10, 20}, thr));                  // equal: accepted
    CHECK(late.accepts({10 + 1e-13, 20 + 1e-13}, thr));  // within epsilon: accepted
    CHECK_FALSE(late.accepts({10, 21}, thr));
    CHECK_FALSE(late.accepts({10 + 1e-11, 0}, thr));
  }
  SECTION("after an improvement the old cost is still accepted for `length` steps") {
    LateAcceptance late(3, {10, 20}, eps);
    const Cost now{8, 5};
    late.record(0, now);
    Cost thr = late.threshold(1, now);  // slot 1 still holds the start cost
    CHECK(same(thr, {10, 20}));
    CHECK(late.accepts({9.5, 0}, thr));  // worse than now, no worse than 3 steps ago
    late.record(1, now);
    late.record(2, now);
    thr = late.threshold(3, now);  // slot 0 again: written at step 0
    CHECK(same(thr, now));
    CHECK_FALSE(late.accepts({9.5, 0}, thr));
    CHECK(late.accepts({8, 5}, thr));
  }
  SECTION("a current cost worse than the late one is the threshold") {
    const LateAcceptance late(2, {10, 20}, eps);
    const Cost thr = late.threshold(5, {12, 0});
    CHECK(same(thr, {12, 0}));
    CHECK(late.accepts({11, 50}, thr));
    CHECK_FALSE(late.accepts({12.5, 0}, thr));
  }
  SECTION("a step not recorded keeps its slot") {
    LateAcceptance late(2, {10, 20}, eps);
    late.record(0, {8, 5});
    // step 1 skipped (no record)
    CHECK(same(late.threshold(3, {8, 5}), {10, 20}));
    CHECK(same(late.threshold(2, {8, 5}), {8, 5}));
  }
  CHECK_THROWS_AS(LateAcceptance(0, {1, 1}, eps), std::invalid_argument);
}

TEST_CASE("memetic options: the search's constants as defaults", "[search]") {
  const MemeticOptions o;
  CHECK(o.late_acceptance_length == 40);
  CHECK(o.mutation_rate == 0.5);
  CHECK(o.ruin_min_tasks == 2);
  CHECK(o.ruin_divisor == 10);
  CHECK(o.cost_epsilon == 1e-12);
  CHECK(o.cutoff_slack == 1e-9);
  CHECK(o.bound_tolerance == 1e-9);
  CHECK(o.progress_interval == 2.0);
  CHECK(o.fill_attempts == 50);
  CHECK(o.fill_perturbation_moves == 5);
  CHECK(o.delta_margin == 1e-9);
  CHECK(o.stop_check_interval == 32);
}
