// Cells of K >= 2 arms: parsing, the generators, the per-pair relations (pairs that cannot meet
// skipped; built on demand when a cold dense build does not fit the time limit) and the verifier
// on hand-made three-arm schedules.
#include <catch2/catch.hpp>
#include <functional>
#include <set>

#include "core/rng.hpp"
#include "model/cell_conflicts.hpp"
#include "model/conflict_cache.hpp"
#include "model/generators.hpp"
#include "model/instance.hpp"
#include "model/plan_file.hpp"
#include "model/verify.hpp"
#include "tests/support.hpp"

using namespace duet;

namespace {

std::string error_of(const nlohmann::json& j) {
  try {
    (void)Instance::from_json(j);
  } catch (const InstanceError& e) {
    return e.what();
  }
  return "";
}

// The line of three arms, small enough for the dense relations.
const Instance& line3() {
  static const Instance cell = line_cell(3, 40, 7, 0.0);
  return cell;
}

// A two-arm instance of arms a < b of `cell` and the tasks either serves: its relation must be
// the cell's relation of that pair, bit for bit (the nodes are the same, in the same order).
Instance pair_instance(const Instance& cell, int a, int b) {
  nlohmann::json j = cell.to_json();
  nlohmann::json arms = nlohmann::json::object();
  arms[cell.arm_name(a)] = j["arms"][cell.arm_name(a)];
  arms[cell.arm_name(b)] = j["arms"][cell.arm_name(b)];
  j["arms"] = arms;
  nlohmann::json tasks = nlohmann::json::array();
  for (int t = 0; t < cell.num_tasks(); ++t) {
    if (!cell.serves(a, t) && !cell.serves(b, t)) continue;
    nlohmann::json task = j["tasks"][t];
    nlohmann::json names = nlohmann::json::array();
    for (const int k : {a, b})
      if (cell.serves(k, t)) names.push_back(cell.arm_name(k));
    task["arms"] = names;
    tasks.push_back(task);
  }
  j["tasks"] = tasks;
  return Instance::from_json(j);
}

}  // namespace

TEST_CASE("K-arm instances: names, order, round trip and two-arm files unchanged",
          "[model][cells][fast]") {
  const Instance& cell = line3();
  REQUIRE(cell.num_arms() == 3);
  CHECK(cell.arm_name(0) == "A");
  CHECK(cell.arm_name(2) == "C");
  CHECK(cell.arm_index("B") == 1);
  CHECK(cell.arm_index("D") == -1);
  const Instance back = Instance::from_json(cell.to_json());
  CHECK(back.fingerprint() == cell.fingerprint());
  for (int a = 0; a < 3; ++a) CHECK(back.nodes(a).travel == cell.nodes(a).travel);
  // Tasks list their eligible arms by name; no task of the line is open to A and C.
  for (const Task& t : cell.tasks()) CHECK(!(t.allowed[0] && t.allowed[2]));

  // Arbitrary names, ordered by name as a JSON object orders its keys.
  nlohmann::json j = cell.to_json();
  nlohmann::json arms = nlohmann::json::object();
  arms["right"] = j["arms"]["C"];
  arms["left"] = j["arms"]["A"];
  arms["middle"] = j["arms"]["B"];
  j["arms"] = arms;
  for (auto& t : j["tasks"])
    if (t.contains("arms"))
      for (auto& n : t["arms"]) n = n == "A" ? "left" : n == "B" ? "middle" : "right";
  const Instance renamed = Instance::from_json(j);
  CHECK(renamed.arm_name(0) == "left");
  CHECK(renamed.arm_name(1) == "middle");
  CHECK(renamed.arm_name(2) == "right");
  CHECK(renamed.arm(2).base == cell.arm(2).base);
  for (int t = 0; t < cell.num_tasks(); ++t)
    for (int a = 0; a < 3; ++a) CHECK(renamed.serves(a, t) == cell.serves(a, t));

  // A two-arm file is read and written as before: the line of two is paper102's two arms.
  const Instance two = line_cell(2, 30, 1, 0.0);
  CHECK(two.to_json()["arms"] == paper102().to_json()["arms"]);
}

TEST_CASE("K-arm instances: bad input names the field", "[model][cells][fast]") {
  const nlohmann::json good = line3().to_json();
  auto with = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json j = good;
    edit(j);
    return error_of(j);
  };
  CHECK(with([](nlohmann::json& j) { j["arms"].erase("B"), j["arms"].erase("C"); }) ==
        "arms: a cell has at least 2 arms");
  CHECK(with([](nlohmann::json& j) {
          j["arms"]["a b"] = j["arms"]["A"];
        }).find("arms.a b: an arm's name is 1 to 32 letters") == 0);
  CHECK(with([](nlohmann::json& j) { j["tasks"][0]["arms"] = {"Z"}; }) ==
        "tasks[0].arms: unknown arm \"Z\"");
  CHECK(with([](nlohmann::json& j) { j["tasks"][0]["arms"] = {1}; }) ==
        "tasks[0].arms: unknown arm 1");
  CHECK(with([](nlohmann::json& j) {
          const char* extra[] = {"D", "E", "F", "G", "H", "I", "J", "K", "L",
                                 "M", "N", "O", "P", "Q", "R", "S", "T"};
          for (const char* name : extra) j["arms"][name] = j["arms"]["A"];
        }) == "arms: more than 16 arms");
  // A third arm whose home touches B's home.
  CHECK(with([](nlohmann::json& j) {
          j["arms"]["D"] = j["arms"]["B"];
          j["arms"]["D"]["base"] = {j["arms"]["B"]["base"][0].get<double>() + 100.0, 0.0};
          j["arms"]["D"]["home"] = {
              {"point", {j["arms"]["B"]["base"][0].get<double>() + 100.0, 700.0}}};
        }) == "arms.D.home: collides with arm B's home");
}

TEST_CASE("generators: line and table cells", "[model][cells][fast]") {
  for (const int k : {2, 3, 5}) {
    const Instance cell = line_cell(k, 60, 3, 0.25);
    REQUIRE(cell.num_arms() == k);
    for (int a = 0; a + 1 < k; ++a)
      CHECK(cell.arm(a + 1).base.x() - cell.arm(a).base.x() == Approx(600.0));
    CHECK(cell.arm(0).base.x() == Approx(-300.0 * (k - 1)));
    // Same seed, same cell; another seed, another.
    CHECK(line_cell(k, 60, 3, 0.25).fingerprint() == cell.fingerprint());
    CHECK(line_cell(k, 60, 4, 0.25).fingerprint() != cell.fingerprint());
    for (int t = 0; t < cell.num_tasks(); ++t) {
      int by = 0;
      for (int a = 0; a < k; ++a) {
        if (!cell.serves(a, t)) continue;
        ++by;
        CHECK(std::abs(cell.tasks()[t].point.x() - cell.arm(a).base.x()) <= 450.0);
      }
      CHECK((by == 1 || by == 2));
    }
  }
  const Instance table = table_cell(4, 120, 2, 0.0);
  REQUIRE(table.num_arms() == 4);
  for (int a = 0; a < 4; ++a) CHECK(table.arm(a).base.norm() == Approx(650.0));
  std::set<int> counts;
  for (int t = 0; t < table.num_tasks(); ++t) {
    int by = 0;
    for (int a = 0; a < 4; ++a) by += table.serves(a, t);
    counts.insert(by);
  }
  CHECK(counts.count(1) == 1);
  CHECK(counts.count(2) == 1);
  CHECK_THROWS_AS(table_cell(3, 10, 1, 0.0), UsageError);
  CHECK_THROWS_AS(line_cell(1, 10, 1, 0.0), UsageError);
  CHECK_THROWS_AS(line_cell(17, 10, 1, 0.0), UsageError);
}

TEST_CASE("generators: crossing cells give shared tasks to the far arm", "[model][cells][fast]") {
  const Instance all = cross_cell(60, 1, 1.0, 500.0);
  REQUIRE(all.num_tasks() == 60);
  CHECK(all.name() == "cross60-s1");
  CHECK(cross_cell(60, 1, 1.0, 500.0).fingerprint() == all.fingerprint());
  for (int t = 0; t < all.num_tasks(); ++t) {
    const Vec2 p = all.tasks()[t].point;
    CHECK(std::abs(p.x()) <= 250.0);
    CHECK((p.y() >= 300.0 && p.y() <= 650.0));
    // Only points both arms reach are drawn, and every one goes to the arm whose base is farther.
    CHECK(all.serves(0, t) == (p.x() > 0.0));
    CHECK(all.serves(1, t) == (p.x() <= 0.0));
  }
  // Half of them: 30 crossed (one arm, the far one), 30 open to both.
  const Instance half = cross_cell(60, 1, 0.5, 400.0);
  CHECK(half.name() == "cross60-s1-c0.50-w400");
  int open = 0;
  for (int t = 0; t < half.num_tasks(); ++t) {
    const Vec2 p = half.tasks()[t].point;
    CHECK(std::abs(p.x()) <= 200.0);
    if (half.serves(0, t) && half.serves(1, t)) {
      ++open;
    } else {
      CHECK(half.serves(0, t) == (p.x() > 0.0));
    }
  }
  CHECK(open == 30);
  // On a line, crossed shared tasks go to the neighbour whose base is farther; none crossed
  // draws the cell of before.
  const Instance line = line_cell(3, 80, 2, 0.0, 1.0);
  CHECK(line.name() == "line3-80-s2-x1.00");
  const Instance open_line = line_cell(3, 80, 2, 0.0);
  CHECK(line_cell(3, 80, 2, 0.0, 0.0).fingerprint() == open_line.fingerprint());
  for (int t = 0; t < line.num_tasks(); ++t) {
    const Vec2 p = line.tasks()[t].point;
    int by = 0;
    for (int a = 0; a < 3; ++a) by += line.serves(a, t);
    REQUIRE(by == 1);
    int shared_by = 0;
    for (int a = 0; a < 3; ++a) shared_by += open_line.serves(a, t);
    if (shared_by < 2) continue;
    for (int a = 0; a < 3; ++a)
      if (open_line.serves(a, t) && !line.serves(a, t))
        for (int b = 0; b < 3; ++b)
          if (line.serves(b, t))
            CHECK((p - line.arm(b).base).norm() >= (p - line.arm(a).base).norm());
  }
  CHECK_THROWS_AS(cross_cell(10, 1, 1.5, 500.0), UsageError);
  CHECK_THROWS_AS(cross_cell(10, 1, 1.0, 0.0), UsageError);
  CHECK_THROWS_AS(line_cell(3, 10, 1, 0.6, 0.6), UsageError);
}

TEST_CASE("per-pair relations: each equals its two-arm cell's, far pairs are skipped soundly",
          "[model][cells]") {
  const Instance& cell = line3();
  const ConflictOptions options;
  const CellConflicts conflicts(cell, options);
  REQUIRE(conflicts.pairs().size() == 3);
  CHECK(conflicts.can_meet(0, 1));
  CHECK(conflicts.can_meet(1, 2));
  CHECK_FALSE(conflicts.can_meet(0, 2));  // 1 200 mm apart, each kept to its own side
  for (const ArmPair p : conflicts.pairs()) {
    const Instance two = pair_instance(cell, p.first, p.second);
    const ConflictRelation alone(two, options);
    const ConflictRelation& mine = conflicts.pair(p.first, p.second);
    REQUIRE(alone.states(0) == mine.states(0));
    REQUIRE(alone.states(1) == mine.states(1));
    if (mine.never()) {
      // The skip is a proof: the full relation of the pair has no conflict at all.
      for (const std::uint64_t w : alone.bits()) CHECK(w == 0);
    } else {
      CHECK(alone.bits() == mine.bits());
    }
    // conflict() of the cell answers for either order of the two arms.
    Rng rng(5);
    for (int k = 0; k < 200; ++k) {
      const ArmState sa{rng.index(cell.nodes(p.first).size()),
                        rng.index(cell.nodes(p.first).size())};
      const ArmState sb{rng.index(cell.nodes(p.second).size()),
                        rng.index(cell.nodes(p.second).size())};
      CHECK(conflicts.conflict(p.first, sa, p.second, sb) == alone.conflict(sa, sb));
      CHECK(conflicts.conflict(p.second, sb, p.first, sa) == alone.conflict(sa, sb));
    }
  }
  // Two arms whose shadows do meet are never declared apart: paper102's A and B.
  CHECK(shadows_can_meet(paper102(), {0, 1}, options));
}

TEST_CASE("cold cache under a short limit: relations on demand, the same answers, nothing cached",
          "[model][cells]") {
  const Instance& cell = line3();
  const std::string dir = test::temp_dir("cold-relations");
  RelationOptions fast;
  fast.cache_dir = dir;
  fast.time_limit = 1e-6;  // no dense build fits: every pair that can meet is on demand
  const LoadedCell cold = load_cell(cell, fast);
  REQUIRE(cold.pairs.size() == 3);
  int meeting = 0;
  for (const PairLoad& p : cold.pairs) {
    INFO(p.arms.first << "-" << p.arms.second);
    const ConflictRelation& r = cold.conflicts->pair(p.arms.first, p.arms.second);
    if (!p.can_meet) continue;  // (0, 2): disjoint, nothing to build
    ++meeting;
    CHECK_FALSE(r.dense());
    CHECK(p.on_demand_reason.rfind("on demand: a dense build would take about ", 0) == 0);
  }
  CHECK(meeting == 2);                    // (0, 1) and (1, 2)
  CHECK(std::filesystem::is_empty(dir));  // an on-demand relation is never cached
  // Without a limit: dense, cached, and every answer the same.
  RelationOptions patient;
  patient.cache_dir = dir;
  const LoadedCell dense = load_cell(cell, patient);
  Rng rng(9);
  for (const PairLoad& p : dense.pairs) {
    if (!p.can_meet) continue;
    CHECK(dense.conflicts->pair(p.arms.first, p.arms.second).dense());
    CHECK(p.on_demand_reason.empty());
    CHECK(p.cache == CacheOutcome::Miss);
    for (int k = 0; k < 2000; ++k) {
      const int na = static_cast<int>(cell.nodes(p.arms.first).size());
      const int nb = static_cast<int>(cell.nodes(p.arms.second).size());
      const ArmState sa{rng.index(na), rng.index(na)}, sb{rng.index(nb), rng.index(nb)};
      CHECK(cold.conflicts->conflict(p.arms.first, sa, p.arms.second, sb) ==
            dense.conflicts->conflict(p.arms.first, sa, p.arms.second, sb));
    }
  }
  // A cached pair costs nothing, so a short limit loads it dense from the cache.
  const LoadedCell warm = load_cell(cell, fast);
  for (const PairLoad& p : warm.pairs)
    if (p.can_meet) CHECK(p.cache == CacheOutcome::Hit);
  std::filesystem::remove_all(dir);
}

TEST_CASE("verifier: hand-made three-arm schedules", "[model][cells][verify]") {
  const Instance& line = line3();
  const CellConflicts lc(line, ConflictOptions{});
  const ArmState home{0, 0};
  auto node = [&](int arm, int task) { return line.nodes(arm).node_of_task[task]; };
  // Tasks r (A's), p (B's) and q (C's) such that B standing at p and C standing at q collide,
  // while every state of one arm's round trip is clear of the other arms resting at home.
  auto clear_trip = [&](int arm, int task) {
    const int u = node(arm, task);
    for (int other = 0; other < 3; ++other) {
      if (other == arm) continue;
      for (const ArmState s : {ArmState{0, u}, ArmState{u, u}})
        if (lc.conflict(arm, s, other, home)) return false;
    }
    return true;
  };
  int r = -1, p = -1, q = -1;
  for (int t = 0; t < line.num_tasks() && r < 0; ++t)
    if (line.serves(0, t) && clear_trip(0, t)) r = t;
  for (int t = 0; t < line.num_tasks() && p < 0; ++t)
    for (int u = 0; u < line.num_tasks() && p < 0; ++u)
      if (t != u && line.serves(1, t) && line.serves(2, u) && clear_trip(1, t) &&
          clear_trip(2, u) && lc.conflict(1, {node(1, t), node(1, t)}, 2, {node(2, u), node(2, u)}))
        p = t, q = u;
  REQUIRE(r >= 0);
  REQUIRE(p >= 0);
  // The cell of those three tasks only, each given to its arm.
  nlohmann::json j = line.to_json();
  nlohmann::json tasks = nlohmann::json::array();
  for (const auto& [t, arm] : {std::pair{r, "A"}, std::pair{p, "B"}, std::pair{q, "C"}}) {
    nlohmann::json task = j["tasks"][t];
    task["arms"] = {arm};
    tasks.push_back(task);
  }
  j["tasks"] = tasks;
  const Instance cell = Instance::from_json(j);
  const CellConflicts conflicts(cell, ConflictOptions{});
  Plan plan(3);
  for (int a = 0; a < 3; ++a) plan.tasks[a] = {a};
  std::vector<std::vector<Operation>> chains;
  for (int a = 0; a < 3; ++a) chains.push_back(operation_chain(cell, a, plan.tasks[a]));
  auto go = [&](int a, int i) { return chains[a][i].end - chains[a][i].start; };
  auto schedule = [&](const std::vector<std::vector<double>>& starts) {
    return schedule_from_starts(cell, plan, starts);
  };
  auto collisions = [&](const Schedule& s) {
    std::vector<std::string> pairs;
    for (const std::string& e : verify_schedule(cell, conflicts, plan, s).errors) {
      std::string who;
      for (const char* arm : {"A", "B", "C"})
        if (e.find(std::string("arm ") + arm) != std::string::npos) who += arm;
      pairs.push_back(e.rfind("collision", 0) == 0 ? who : "other: " + e);
    }
    return pairs;
  };
  using Pairs = std::vector<std::string>;
  // One after the other, A, B, C: nothing overlaps but the others resting at home: valid.
  const double ta = go(0, 0) + go(0, 1), tb = go(1, 0) + go(1, 1);
  CHECK(collisions(schedule({{0.0, go(0, 0)}, {ta, ta + go(1, 0)}, {ta + tb, ta + tb + go(2, 0)}}))
            .empty());
  // B and C both out, B standing at p from go(1, 0) to 5, C at q from go(2, 0) to 5: they
  // collide, only they, in one stay pair (both poses) at least.
  const Schedule both_out = schedule({{0.0, go(0, 0)}, {0.0, 5.0}, {0.0, 5.0}});
  const Pairs bc = collisions(both_out);
  REQUIRE_FALSE(bc.empty());
  for (const std::string& who : bc) CHECK(who == "BC");
  bool poses = false;
  for (const std::string& e : verify_schedule(cell, conflicts, plan, both_out).errors)
    poses = poses || (e.find("arm B at " + cell.node_label(1, 1)) != std::string::npos &&
                      e.find("arm C at " + cell.node_label(2, 1)) != std::string::npos);
  CHECK(poses);
  // C goes to q and straight back; B leaves home the instant C is back (touching intervals do
  // not clash): valid. Leaving 0.01 s earlier, B's outbound move overlaps C's return move and
  // collides exactly when the relation says those two moves conflict.
  const double c_back = go(2, 0) + go(2, 1);
  const Schedule handover =
      schedule({{0.0, go(0, 0)}, {c_back, c_back + go(1, 0)}, {0.0, go(2, 0)}});
  CHECK(collisions(handover).empty());
  const double early = c_back - 0.01;
  const Pairs overlap =
      collisions(schedule({{0.0, go(0, 0)}, {early, early + go(1, 0)}, {0.0, go(2, 0)}}));
  CHECK(overlap.empty() == !conflicts.conflict(2, {1, 0}, 1, {0, 1}));
  for (const std::string& who : overlap) CHECK(who == "BC");
  // A never meets C: A's trip at any time alongside C's.
  for (const double shift : {0.0, 0.3, 1.0}) {
    const double b0 = shift + ta + c_back;  // B after both
    // No error at all: A and C overlap freely, B comes after both.
    CHECK(collisions(schedule({{shift, shift + go(0, 0)}, {b0, b0 + go(1, 0)}, {0.0, go(2, 0)}}))
              .empty());
  }
  // Wrong shapes of plan or schedule are reported, not trusted.
  Plan two = plan;
  two.tasks.pop_back();
  CHECK_FALSE(verify_schedule(cell, conflicts, two, both_out).ok());
  // The two-arm overload refuses a three-arm cell.
  CHECK_FALSE(verify_schedule(cell, conflicts.pair(0, 1), plan, both_out).ok());

  const Schedule one_by_one =
      schedule({{0.0, go(0, 0)}, {ta, ta + go(1, 0)}, {ta + tb, ta + tb + go(2, 0)}});
  // A plan file of three arms round-trips, and naming an arm the cell lacks is an error.
  PlanFile file;
  file.plan = plan;
  file.schedule = one_by_one;
  file.timing = "serial";
  const nlohmann::json written = plan_to_json(cell, file);
  CHECK(written["sequences"].size() == 3);
  const PlanFile again = plan_from_json(cell, written);
  CHECK(again.plan == plan);
  nlohmann::json bad = written;
  bad["sequences"]["D"] = nlohmann::json::array();
  CHECK_THROWS_WITH(plan_from_json(cell, bad), "sequences.D: the instance has no arm of this name");
}
