// TimedEventBuilder against timed_event_problem, on chains of
// related plans as a local search makes them (one arm changed, both changed, the base moved on),
// dense and on-demand relations; ConflictRelation::conflicts against conflict().
#include <catch2/catch.hpp>

#include "bench/random_problems.hpp"
#include "core/rng.hpp"
#include "model/generators.hpp"
#include "model/problem_builder.hpp"

using namespace duet;

namespace {

// A swap inside one arm, or a shared task handed to the other arm.
Plan neighbour(const Instance& inst, const Plan& base, Rng& rng) {
  Plan p = base;
  const auto a = static_cast<std::size_t>(rng.index(2));
  auto& s = p.tasks[a];
  if (s.size() < 2) return p;
  const auto i = static_cast<std::size_t>(rng.index(static_cast<int>(s.size())));
  if (rng.chance(0.5) &&
      inst.nodes(static_cast<int>(1 - a)).node_of_task[static_cast<std::size_t>(s[i])] >= 0) {
    p.tasks[1 - a].push_back(s[i]);
    s.erase(s.begin() + static_cast<std::ptrdiff_t>(i));
  } else {
    std::swap(s[i], s[static_cast<std::size_t>(rng.index(static_cast<int>(s.size())))]);
  }
  return p;
}

void check_chain_of_plans(const Instance& inst, const ConflictRelation& rel, int steps) {
  TimedEventBuilder builder(inst, rel);
  Rng rng(99);
  Plan base = bench::random_plan(inst, rng);
  builder.set_base(base);
  int both = 0;  // plans that change both arms (the builder's second path)
  for (int k = 0; k < steps; ++k) {
    const Plan p = neighbour(inst, base, rng);
    both += p.tasks[0] != base.tasks[0] && p.tasks[1] != base.tasks[1];
    REQUIRE(builder.build(p) == timed_event_problem(inst, rel, p));
    if (rng.chance(0.3)) {  // accepted: the base moves on
      base = p;
      builder.set_base(base);
    }
  }
  CHECK(both >= steps / 10);
  const Plan other = bench::random_plan(inst, rng);  // unrelated to the base
  CHECK(builder.build(other) == timed_event_problem(inst, rel, other));
}

// ConflictRelation::conflicts (one state against a list) against conflict(), both sides.
void check_batch(const Instance& inst, const ConflictRelation& rel) {
  Rng rng(7);
  auto state = [&](int side) {
    const int nodes =
        static_cast<int>(inst.nodes(side == 0 ? rel.arms().first : rel.arms().second).size());
    return ArmState{rng.index(nodes), rng.index(nodes)};
  };
  int conflicting = 0;
  for (int k = 0; k < 200; ++k) {
    const int side = rng.index(2);
    const ArmState s = state(side);
    std::vector<ArmState> others;
    for (int q = 0; q < 30; ++q) others.push_back(state(1 - side));
    std::vector<std::uint8_t> out(others.size(), 2);
    rel.conflicts(side, s, others, out.data());
    for (std::size_t q = 0; q < others.size(); ++q) {
      const bool expect = side == 0 ? rel.conflict(s, others[q]) : rel.conflict(others[q], s);
      REQUIRE(out[q] == (expect ? 1 : 0));
      conflicting += expect;
    }
  }
  CHECK(conflicting > 0);
}

}  // namespace

TEST_CASE("problem builder equals the full build (dense relation)", "[model]") {
  const Instance inst = paper102();
  const ConflictRelation rel(inst, {});
  REQUIRE(rel.dense());
  check_chain_of_plans(inst, rel, 300);
  check_batch(inst, rel);
}

TEST_CASE("problem builder equals the full build (on-demand relation)", "[model][fast]") {
  const Instance inst = random_cell(30, 5, 0.3);
  ConflictOptions o;
  o.dense_limit = 1000;  // force the on-demand path
  const ConflictRelation rel(inst, o);
  REQUIRE(!rel.dense());
  check_chain_of_plans(inst, rel, 200);
  check_batch(inst, rel);
  const ConflictRelation fresh(inst, o);  // the batch first, on a memo that knows nothing yet
  check_batch(inst, fresh);
}
