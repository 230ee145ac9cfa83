// The search moves (solvers/search/operators/): each keeps the plan valid, does what its
// name says, keeps its busy-time delta equal to the full pass, respects which arm may serve
// a task; and the memetic search counts them.
#include <catch2/catch.hpp>

#include <algorithm>
#include <memory>
#include <string>

#include "bench/random_problems.hpp"
#include "model/generators.hpp"
#include "solvers/search/memetic.hpp"
#include "solvers/search/operators/busy_time.hpp"
#include "solvers/search/operators/registry.hpp"
#include "solvers/seed/sync_ga.hpp"

using namespace duet;

namespace {

using Seq = std::vector<int>;

// A random cell with work times (so that moving a task between arms moves its work) and
// the given return_home.
Instance cell(int tasks, std::uint64_t seed, double restricted, bool return_home) {
  nlohmann::json j = random_cell(tasks, seed, restricted).to_json();
  Rng rng(seed + 100);
  for (auto& t : j["tasks"]) t["work"] = rng.uniform(0.0, 0.5);
  j["return_home"] = return_home;
  return Instance::from_json(j);
}

std::unique_ptr<LocalMove> move_named(const Instance& instance, const std::string& name) {
  for (auto& m : local_search_moves(instance))
    if (m->name() == name) return std::move(m);
  FAIL("no move " << name);
  return nullptr;
}

// Whether each arm serves every task the plan gives it (cell(5, 5, ...) above: arm A serves
// tasks 0 and 4 only, B all five); the moves index travel times by the arm's nodes.
bool serves_plan(const Instance& instance, const Plan& p) {
  for (int a = 0; a < 2; ++a)
    for (const int t : p.tasks[a])
      if (!instance.serves(a, t)) return false;
  return true;
}

ArmTimes full_pass(const Instance& instance, const Plan& p) {
  ArmTimes t(p.arms());
  for (int a = 0; a < p.arms(); ++a)
    t[static_cast<std::size_t>(a)] =
        arm_busy_time(instance, a, p.tasks[static_cast<std::size_t>(a)]);
  return t;
}

double longer_arm(const Instance& instance, const Plan& p) {
  const ArmTimes b = full_pass(instance, p);
  return std::max(b[0], b[1]);
}

Seq without(Seq s, int t) {
  std::erase(s, t);
  return s;
}

// `after` is `before` with one element moved.
bool is_relocation(const Seq& before, const Seq& after) {
  if (before.size() != after.size() || before == after) return false;
  for (const int t : before)
    if (without(before, t) == without(after, t)) return true;
  return false;
}

// `after` is `before` with two positions exchanged.
bool is_swap(const Seq& before, const Seq& after) {
  std::vector<std::size_t> diff;
  for (std::size_t q = 0; q < before.size(); ++q)
    if (before[q] != after[q]) diff.push_back(q);
  return before.size() == after.size() && diff.size() == 2 && before[diff[0]] == after[diff[1]] &&
         before[diff[1]] == after[diff[0]];
}

// `after` is `before` with one segment of at least two tasks reversed.
bool is_reversal(const Seq& before, const Seq& after) {
  for (std::size_t i = 0; i < before.size(); ++i)
    for (std::size_t j = i + 1; j < before.size(); ++j) {
      Seq r = before;
      std::reverse(r.begin() + static_cast<std::ptrdiff_t>(i),
                   r.begin() + static_cast<std::ptrdiff_t>(j) + 1);
      if (r == after) return true;
    }
  return false;
}

// The plan `p` before and after every application of `name` on random plans of `instance`:
// valid; applied means changed; not applied means untouched; evaluate() changes nothing and
// its busy times equal the full pass of the applied plan; draw, evaluate and apply do what the
// one-call apply does, draw for draw. Returns how many applied.
template <class Check>
int exercise(const Instance& instance, const std::string& name, int rounds, Check check) {
  const auto move = move_named(instance, name);
  Rng rng(7);
  int applied = 0;
  for (int round = 0; round < rounds; ++round) {
    Plan p = bench::random_plan(instance, rng);
    ArmTimes busy = full_pass(instance, p);
    for (int k = 0; k < 20; ++k) {  // the plan changes on; each delta starts exact
      const Plan before = p;
      const ArmTimes busy_before = busy;
      const int arm = rng.index(instance.num_arms());
      // The one-call apply on a copy, from the same draws.
      Rng twin = rng;
      Plan one_call = p;
      ArmTimes one_call_busy = busy;
      const bool one_call_applied = move->apply(one_call, arm, one_call_busy, twin);
      MoveDraw drawn;
      if (!move->draw(p, arm, rng, drawn)) {
        REQUIRE_FALSE(one_call_applied);
        REQUIRE(p == before);
        REQUIRE(busy == busy_before);
        continue;
      }
      move->evaluate(p, drawn, busy);
      REQUIRE(p == before);  // evaluating changes nothing
      move->apply(p, drawn);
      REQUIRE(one_call_applied);
      REQUIRE(p == one_call);
      REQUIRE(busy == one_call_busy);
      REQUIRE(rng.next() == twin.next());  // the same draws spent
      ++applied;
      REQUIRE(p != before);
      REQUIRE_NOTHROW(validate_plan(instance, p));
      const ArmTimes exact = full_pass(instance, p);
      for (std::size_t a = 0; a < static_cast<std::size_t>(instance.num_arms()); ++a)
        REQUIRE(busy[a] == Approx(exact[a]).margin(1e-9));
      check(before, p, arm);
      busy = exact;
    }
  }
  return applied;
}

// Both return_home settings, shared and arm-only tasks.
std::vector<Instance> cells() {
  std::vector<Instance> v;
  v.push_back(cell(14, 3, 0.3, true));
  v.push_back(cell(14, 4, 0.3, false));
  v.push_back(cell(5, 5, 0.0, true));
  return v;
}

}  // namespace

TEST_CASE("registry: the local-search moves in draw order", "[search]") {
  const Instance inst = paper102();
  std::vector<std::string> names;
  for (const auto& m : local_search_moves(inst)) names.emplace_back(m->name());
  CHECK(names == std::vector<std::string>{"relocate", "swap", "reverse", "hand-over", "exchange"});
  CHECK(make_ruin_and_recreate(inst, {})->name() == "ruin-and-recreate");
}

TEST_CASE("busy time: edges and insertion and removal costs add up to the full pass",
          "[search][fast]") {
  for (const Instance& inst : cells()) {
    Rng rng(11);
    for (int k = 0; k < 30; ++k) {
      const Plan p = bench::random_plan(inst, rng);
      for (int a = 0; a < 2; ++a) {
        const Seq& s = p.tasks[static_cast<std::size_t>(a)];
        double sum = 0.0;
        for (std::size_t q = 0; q <= s.size(); ++q) sum += edge_time(inst, a, s, q);
        for (const int t : s) sum += inst.tasks()[static_cast<std::size_t>(t)].work.value();
        CHECK(sum == Approx(arm_busy_time(inst, a, s)).margin(1e-9));
        for (std::size_t i = 0; i < s.size(); ++i) {
          Seq r = s;
          r.erase(r.begin() + static_cast<std::ptrdiff_t>(i));
          CHECK(arm_busy_time(inst, a, s) - removal_cost(inst, a, s, i) ==
                Approx(arm_busy_time(inst, a, r)).margin(1e-9));
          CHECK(arm_busy_time(inst, a, r) + insertion_cost(inst, a, r, i, s[i]) ==
                Approx(arm_busy_time(inst, a, s)).margin(1e-9));
        }
      }
    }
  }
}

TEST_CASE("relocate: moves one task within the arm", "[search][fast]") {
  for (const Instance& inst : cells())
    CHECK(exercise(inst, "relocate", 40, [](const Plan& before, const Plan& after, int arm) {
            CHECK(is_relocation(before.tasks[arm], after.tasks[arm]));
            CHECK(before.tasks[1 - arm] == after.tasks[1 - arm]);
          }) > 0);
  // Hand-made: on one task there is nothing to relocate.
  const Instance inst = cell(5, 5, 0.0, true);
  const auto move = move_named(inst, "relocate");
  Plan p(2);
  p.tasks[0] = {0};
  p.tasks[1] = {1, 2, 3, 4};
  REQUIRE(serves_plan(inst, p));
  ArmTimes busy = full_pass(inst, p);
  Rng rng(1);
  CHECK_FALSE(move->apply(p, 0, busy, rng));
}

TEST_CASE("swap: exchanges two tasks of the arm", "[search][fast]") {
  for (const Instance& inst : cells())
    CHECK(exercise(inst, "swap", 40, [](const Plan& before, const Plan& after, int arm) {
            CHECK(is_swap(before.tasks[arm], after.tasks[arm]));
            CHECK(before.tasks[1 - arm] == after.tasks[1 - arm]);
          }) > 0);
  // Hand-made: two tasks, so every applied swap turns the arm around.
  const Instance inst = cell(5, 5, 0.0, true);
  const auto move = move_named(inst, "swap");
  Rng rng(2);
  int applied = 0;
  for (int k = 0; k < 20; ++k) {
    Plan p(2);
    p.tasks[0] = {4, 0};
    p.tasks[1] = {1, 2, 3};
    REQUIRE(serves_plan(inst, p));
    ArmTimes busy = full_pass(inst, p);
    if (!move->apply(p, 0, busy, rng)) continue;
    ++applied;
    CHECK(p.tasks[0] == Seq{0, 4});
  }
  CHECK(applied > 0);
}

TEST_CASE("reverse: reverses a segment of the arm (2-opt)", "[search][fast]") {
  for (const Instance& inst : cells())
    CHECK(exercise(inst, "reverse", 40, [](const Plan& before, const Plan& after, int arm) {
            CHECK(is_reversal(before.tasks[arm], after.tasks[arm]));
            CHECK(before.tasks[1 - arm] == after.tasks[1 - arm]);
          }) > 0);
  // Hand-made: three tasks; a reversal keeps the set and changes the order.
  const Instance inst = cell(5, 5, 0.0, true);
  const auto move = move_named(inst, "reverse");
  Rng rng(3);
  for (int k = 0; k < 20; ++k) {
    Plan p(2);
    p.tasks[1] = {1, 2, 3};
    p.tasks[0] = {0, 4};
    REQUIRE(serves_plan(inst, p));
    ArmTimes busy = full_pass(inst, p);
    if (!move->apply(p, 1, busy, rng)) continue;
    CHECK(is_reversal(Seq{1, 2, 3}, p.tasks[1]));
  }
}

TEST_CASE("hand over: gives one shared task to the other arm", "[search][fast]") {
  for (const Instance& inst : cells())
    CHECK(exercise(inst, "hand-over", 40, [&](const Plan& before, const Plan& after, int arm) {
            const Seq& s = before.tasks[arm];
            REQUIRE(after.tasks[arm].size() + 1 == s.size());
            int given = -1;
            for (const int t : s)
              if (without(s, t) == after.tasks[arm]) given = t;
            REQUIRE(given >= 0);
            CHECK(inst.nodes(1 - arm).node_of_task[given] >= 0);  // the other arm may serve it
            CHECK(without(after.tasks[1 - arm], given) == before.tasks[1 - arm]);
          }) > 0);
  // Only arm-only tasks: nothing to hand over.
  const Instance only = cell(10, 6, 1.0, true);
  CHECK(exercise(only, "hand-over", 20, [](const Plan&, const Plan&, int) {}) == 0);
}

TEST_CASE("exchange: swaps a task of each arm, both shared", "[search][fast]") {
  for (const Instance& inst : cells())
    CHECK(exercise(inst, "exchange", 40, [&](const Plan& before, const Plan& after, int arm) {
            for (int a = 0; a < 2; ++a) REQUIRE(before.tasks[a].size() == after.tasks[a].size());
            std::vector<std::size_t> diff;
            const Seq& s = before.tasks[arm];
            for (std::size_t q = 0; q < s.size(); ++q)
              if (s[q] != after.tasks[arm][q]) diff.push_back(q);
            REQUIRE(diff.size() == 1);
            const int mine = s[diff[0]], theirs = after.tasks[arm][diff[0]];
            Seq o = after.tasks[1 - arm];
            std::replace(o.begin(), o.end(), mine, theirs);
            CHECK(o == before.tasks[1 - arm]);
            CHECK(inst.nodes(1 - arm).node_of_task[mine] >= 0);
            CHECK(inst.nodes(arm).node_of_task[theirs] >= 0);
          }) > 0);
  const Instance only = cell(10, 6, 1.0, true);
  CHECK(exercise(only, "exchange", 20, [](const Plan&, const Plan&, int) {}) == 0);
}

TEST_CASE("ruin and recreate: puts the removed tasks back where they cost least",
          "[search][fast]") {
  for (const Instance& inst : cells()) {
    Rng rng(9);
    const auto ruin = make_ruin_and_recreate(inst, {});
    for (int k = 0; k < 50; ++k) {
      Plan p = bench::random_plan(inst, rng);
      ArmTimes busy = full_pass(inst, p);
      CHECK(ruin->apply(p, 0, busy, rng));
      REQUIRE_NOTHROW(validate_plan(inst, p));
      const ArmTimes exact = full_pass(inst, p);
      CHECK(busy[0] == Approx(exact[0]).margin(1e-9));
      CHECK(busy[1] == Approx(exact[1]).margin(1e-9));
    }
    // One task removed (min_tasks 1, index(1) = 0 extra): the result is that task moved to
    // an insertion with the least longer-arm busy time.
    const auto one = make_ruin_and_recreate(inst, RuinOptions{1, 1000, 1e-12});
    for (int k = 0; k < 50; ++k) {
      const Plan before = bench::random_plan(inst, rng);
      Plan p = before;
      ArmTimes busy = full_pass(inst, p);
      one->apply(p, 0, busy, rng);
      // The moved task: any whose removal leaves the same plan (all, when it went back).
      bool least = false;
      for (int t = 0; t < inst.num_tasks() && !least; ++t) {
        if (without(before.tasks[0], t) != without(p.tasks[0], t) ||
            without(before.tasks[1], t) != without(p.tasks[1], t))
          continue;
        Plan ruined = p;
        for (auto& s : ruined.tasks) std::erase(s, t);
        least = true;
        for (int a = 0; a < 2; ++a) {
          if (inst.nodes(a).node_of_task[t] < 0) continue;
          for (std::size_t q = 0; q <= ruined.tasks[a].size(); ++q) {
            Plan alt = ruined;
            alt.tasks[a].insert(alt.tasks[a].begin() + static_cast<std::ptrdiff_t>(q), t);
            least = least && longer_arm(inst, p) <= longer_arm(inst, alt) + 1e-9;
          }
        }
      }
      CHECK(least);
    }
    // Nothing removed (min_tasks 0): the plan stays as it is.
    const auto none = make_ruin_and_recreate(inst, RuinOptions{0, 1000, 1e-12});
    const Plan before = bench::random_plan(inst, rng);
    Plan p = before;
    ArmTimes busy = full_pass(inst, p);
    none->apply(p, 0, busy, rng);
    CHECK(p == before);
  }
}

TEST_CASE("every move on a three-arm line: valid plans, exact deltas, tasks between eligible arms",
          "[search][fast][cells]") {
  const Instance line = line_cell(3, 24, 5, 0.0);
  for (const auto& m : local_search_moves(line)) {
    const std::string name(m->name());
    INFO(name);
    CHECK(exercise(line, name, 40, [&](const Plan& before, const Plan& after, int arm) {
            // The arm drawn changes; one other arm at most (hand-over, exchange), and every
            // task stays with an arm that serves it (validate_plan in exercise()).
            int changed = 0;
            for (int a = 0; a < 3; ++a) changed += before.tasks[a] != after.tasks[a] && a != arm;
            CHECK(changed <= (name == "hand-over" || name == "exchange" ? 1 : 0));
          }) > 0);
  }
  const auto ruin = make_ruin_and_recreate(line, {});
  Rng rng(9);
  for (int k = 0; k < 30; ++k) {
    Plan p = bench::random_plan(line, rng);
    ArmTimes busy = full_pass(line, p);
    ruin->apply(p, 0, busy, rng);
    REQUIRE_NOTHROW(validate_plan(line, p));
    const ArmTimes exact = full_pass(line, p);
    for (std::size_t a = 0; a < 3; ++a) CHECK(busy[a] == Approx(exact[a]).margin(1e-9));
  }
}
