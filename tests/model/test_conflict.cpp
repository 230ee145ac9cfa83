#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "core/rng.hpp"
#include "model/conflict.hpp"
#include "model/conflict_cache.hpp"
#include "model/generators.hpp"
#include "tests/support.hpp"

using namespace duet;

namespace {

Config at(const StateSweep& w, double s) {
  return {w.q0.q1 + s * w.dq.q1, w.q0.q2 + s * w.dq.q2};
}

// Smallest clearance between any shape of A at q and any shape of B at r (base-base
// excluded: bases never move).
double clearance_at(const ArmModel& a, const Config& q, const ArmModel& b, const Config& r,
                    double margin) {
  const auto sa = shapes(a, q, margin);
  const auto sb = shapes(b, r, margin);
  double best = 1e300;
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t l = 0; l < 3; ++l)
      if (k + l > 0) best = std::min(best, clearance(sa[k], sb[l]));
  return best;
}

// The independent check: the smallest clearance over a (K+1) x (K+1) grid of path
// parameters. It never reports less than the true minimum.
double grid_clearance(const ArmModel& a, const StateSweep& wa, const ArmModel& b,
                      const StateSweep& wb, int k) {
  double best = 1e300;
  for (int i = 0; i <= k; ++i)
    for (int j = 0; j <= k; ++j)
      best = std::min(best, clearance_at(a, at(wa, static_cast<double>(i) / k), b,
                                         at(wb, static_cast<double>(j) / k), 0.0));
  return best;
}

ArmModel test_arm(Vec2 base, double l1, double l2) {
  ArmModel arm;
  arm.base = base;
  arm.link1 = Millimetres(l1);
  arm.link2 = Millimetres(l2);
  arm.base_radius = Millimetres(20);
  arm.link1_radius = Millimetres(15);
  arm.link2_radius = Millimetres(10);
  arm.limits = {Interval{degrees(-360), degrees(360)}, Interval{degrees(-180), degrees(180)}};
  arm.joints = {JointDynamics{1, 0}, JointDynamics{1, 0}};
  return arm;
}

}  // namespace

TEST_CASE("segment distance agrees with dense point sampling", "[model][conflict]") {
  Rng rng(3);
  for (int k = 0; k < 2000; ++k) {
    const Vec2 a(rng.uniform(-10, 10), rng.uniform(-10, 10)),
        b(rng.uniform(-10, 10), rng.uniform(-10, 10));
    const Vec2 c(rng.uniform(-10, 10), rng.uniform(-10, 10)),
        d(rng.uniform(-10, 10), rng.uniform(-10, 10));
    double sampled = 1e300;
    const int n = 400;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        const Vec2 p = a + (b - a) * (static_cast<double>(i) / n);
        const Vec2 q = c + (d - c) * (static_cast<double>(j) / n);
        sampled = std::min(sampled, (p - q).norm());
      }
    const double exact = segment_distance(a, b, c, d);
    const double step = ((b - a).norm() + (d - c).norm()) / n;
    CHECK(exact <= sampled + 1e-12);
    CHECK(exact >= sampled - step);
  }
}

TEST_CASE("hand-made poses that touch, nearly touch and overlap", "[model][conflict][fast]") {
  // A points along +x (tool at x = 50); B points along -x from base X (tool at X - 200).
  // Link-2 clearance is X - 270 mm.
  const ArmModel a = test_arm({-300, 0}, 200, 150);
  const double tol = 1.0;
  auto pose_pair = [&](double x) {
    const ArmModel b = test_arm({x, 0}, 100, 100);
    const StateSweep wa = make_sweep(a, {0, 0}, {0, 0}, 0.0);
    const StateSweep wb = make_sweep(b, {kPi, 0}, {kPi, 0}, 0.0);
    return sweeps_conflict(a, wa, b, wb, 0.0, tol);
  };
  CHECK(pose_pair(270.0));          // touching counts as intersecting
  CHECK(pose_pair(269.999));        // overlapping
  CHECK_FALSE(pose_pair(270.001));  // poses are tested exactly, not within the tolerance
  CHECK_FALSE(pose_pair(300.0));
}

TEST_CASE("hand-made moves that cross, nearly touch and clear", "[model][conflict][fast]") {
  // A's tool sweeps an arc through x = 50 (at q1 = 0) while both end poses are far from B.
  const ArmModel a = test_arm({-300, 0}, 200, 150);
  const double tol = 1.0;
  auto check = [&](double x, bool b_moves) {
    const ArmModel b = test_arm({x, 0}, 100, 100);
    const StateSweep wa = make_sweep(a, {0.6, 0}, {-0.7, 0}, 0.0);
    const StateSweep wb = b_moves ? make_sweep(b, {kPi + 0.5, 0}, {kPi - 0.65, 0}, 0.0)
                                  : make_sweep(b, {kPi, 0}, {kPi, 0}, 0.0);
    // The end poses clear each other, so only the sweep can conflict.
    REQUIRE(clearance_at(a, at(wa, 0), b, at(wb, 0), 0.0) > 10.0);
    REQUIRE(clearance_at(a, at(wa, 1), b, at(wb, 1), 0.0) > 10.0);
    ConflictWitness w;
    const bool c = sweeps_conflict(a, wa, b, wb, 0.0, tol, &w);
    if (c) CHECK(clearance_at(a, at(wa, w.s), b, at(wb, w.t), 0.0) <= tol + 1e-9);
    return c;
  };
  for (const bool b_moves : {false, true}) {
    INFO("B moves: " << b_moves);
    CHECK(check(269.0, b_moves));         // crossing mid-sweep
    CHECK(check(270.0, b_moves));         // touching at the closest instant
    CHECK(check(269.99, b_moves));        // overlapping by 0.01 mm
    CHECK_FALSE(check(272.01, b_moves));  // more than the tolerance apart
    CHECK_FALSE(check(290.0, b_moves));
    (void)check(270.5, b_moves);  // within the tolerance: either answer, but a witness is checked
  }
}

TEST_CASE("the relation never misses a conflict a much finer grid finds", "[model][conflict]") {
  const Instance inst = paper102();
  const double tol = 1.0;
  Rng rng(2024);
  int grid_conflicts = 0, relation_conflicts = 0, near_checked = 0;
  for (int k = 0; k < 3000; ++k) {
    const auto& na = inst.nodes(0);
    const auto& nb = inst.nodes(1);
    // A mix of poses and moves; one pair in four is a pose on some side.
    const int u = rng.index(na.size()), v = rng.chance(0.15) ? u : rng.index(na.size());
    const int w = rng.index(nb.size()), z = rng.chance(0.15) ? w : rng.index(nb.size());
    const StateSweep sa = make_sweep(inst.arm(0), na.config[u], na.config[v], 0.0);
    const StateSweep sb = make_sweep(inst.arm(1), nb.config[w], nb.config[z], 0.0);
    ConflictWitness wit;
    const bool c = sweeps_conflict(inst.arm(0), sa, inst.arm(1), sb, 0.0, tol, &wit);
    const double grid = grid_clearance(inst.arm(0), sa, inst.arm(1), sb, 48);
    grid_conflicts += grid <= 0.0;
    relation_conflicts += c;
    INFO("A " << u << "-" << v << " B " << w << "-" << z << " grid clearance " << grid);
    if (grid <= 0.0) CHECK(c);  // never miss
    if (c)
      CHECK(clearance_at(inst.arm(0), at(sa, wit.s), inst.arm(1), at(sb, wit.t), 0.0) <=
            tol + 1e-9);
    if (!c && grid < 30.0 && near_checked < 200) {
      // Near misses: a grid eight times finer must still find no touching.
      ++near_checked;
      CHECK(grid_clearance(inst.arm(0), sa, inst.arm(1), sb, 384) > 0.0);
    }
  }
  CHECK(grid_conflicts > 500);  // the sample exercises both answers
  CHECK(relation_conflicts < 2900);
  CHECK(near_checked > 20);
}

TEST_CASE("dense and on-demand relations agree on every pair", "[model][conflict][fast]") {
  const Instance inst = Instance::load(test::source_path("tests/data/tiny.json"));
  ConflictOptions dense_opts;
  ConflictOptions lazy_opts;
  lazy_opts.dense_limit = 0;
  ConflictOptions flushing_opts = lazy_opts;
  flushing_opts.memo_bytes = 1;  // the memo is dropped at every new A state
  const ConflictRelation dense(inst, dense_opts);
  const ConflictRelation lazy(inst, lazy_opts);
  const ConflictRelation flushing(inst, flushing_opts);
  REQUIRE(dense.dense());
  REQUIRE_FALSE(lazy.dense());
  int conflicts = 0;
  for (int pass = 0; pass < 2; ++pass)  // the second pass reads the memo
    for (const ArmState a : all_states(inst.nodes(0).size()))
      for (const ArmState b : all_states(inst.nodes(1).size())) {
        CHECK(dense.conflict(a, b) == lazy.conflict(a, b));
        CHECK(dense.conflict(a, b) == flushing.conflict(a, b));
        CHECK(dense.conflict(a, b) == lazy.conflict_unmemoized(a, b));
        CHECK(dense.conflict(a, b) == dense.conflict_unmemoized(a, b));
      }
  for (const ArmState a : all_states(inst.nodes(0).size()))
    for (const ArmState b : all_states(inst.nodes(1).size())) {
      CHECK(dense.conflict(a, b) == dense.conflict({a.v, a.u}, {b.v, b.u}));  // direction-free
      conflicts += dense.conflict(a, b);
    }
  CHECK(conflicts > 0);
}

TEST_CASE("a safety margin only adds conflicts", "[model][conflict][fast]") {
  nlohmann::json j = random_cell(15, 9, 0.0).to_json();
  const Instance plain = Instance::from_json(j);
  j["safety_margin"] = 10.0;
  const Instance padded = Instance::from_json(j);
  const ConflictRelation r0(plain, {});
  const ConflictRelation r5(padded, {});
  int added = 0;
  for (const ArmState a : all_states(plain.nodes(0).size()))
    for (const ArmState b : all_states(plain.nodes(1).size())) {
      if (r0.conflict(a, b)) CHECK(r5.conflict(a, b));
      added += r5.conflict(a, b) && !r0.conflict(a, b);
    }
  CHECK(added > 0);
}

TEST_CASE("the relation cache is trusted only when intact and current",
          "[model][conflict][cache][fast]") {
  const Instance inst = Instance::load(test::source_path("tests/data/tiny.json"));
  const std::string dir = test::temp_dir("cache");
  const CacheOptions cache{dir};
  const ConflictOptions opts;
  const auto first = load_or_build_relation(inst, opts, cache);
  CHECK(first.cache == CacheOutcome::Miss);
  const auto bits = first.relation->bits();
  const auto second = load_or_build_relation(inst, opts, cache);
  CHECK(second.cache == CacheOutcome::Hit);
  CHECK(second.relation->bits() == bits);

  const std::string file = first.cache_file;
  const auto size = std::filesystem::file_size(file);
  auto expect_rebuilt = [&](const std::string& reason) {
    const auto again = load_or_build_relation(inst, opts, cache);
    CHECK(again.cache == CacheOutcome::Rebuilt);
    CHECK(again.cache_problem == reason);
    CHECK(again.relation->bits() == bits);
    CHECK(load_or_build_relation(inst, opts, cache).cache == CacheOutcome::Hit);  // rewritten
  };
  {  // flip one payload bit
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(static_cast<std::streamoff>(size - 3));
    char c = 0;
    f.read(&c, 1);
    c = static_cast<char>(c ^ 0x10);
    f.seekp(static_cast<std::streamoff>(size - 3));
    f.write(&c, 1);
  }
  expect_rebuilt("checksum mismatch");
  std::filesystem::resize_file(file, size - 8);
  expect_rebuilt("truncated payload");
  std::filesystem::resize_file(file, 10);
  expect_rebuilt("truncated header");
  {
    std::ofstream f(file, std::ios::binary | std::ios::trunc);
    f << std::string(200, 'x');
  }
  expect_rebuilt("not a duet relation cache");
  {
    std::ofstream f(file, std::ios::binary | std::ios::app);
    f << "extra";
  }
  // (the previous call rewrote the file; appending makes it over-long)
  expect_rebuilt("trailing bytes");

  // Anything the relation depends on changes the key: a stale file is never read.
  ConflictOptions coarse = opts;
  coarse.tolerance_mm = 2.0;
  CHECK(ConflictRelation::cache_key(inst, coarse) != ConflictRelation::cache_key(inst, opts));
  CHECK(load_or_build_relation(inst, coarse, cache).cache == CacheOutcome::Miss);
  nlohmann::json j = inst.to_json();
  j["tasks"][0]["x"] = j["tasks"][0]["x"].get<double>() + 0.5;
  const Instance moved = Instance::from_json(j);
  CHECK(ConflictRelation::cache_key(moved, opts) != ConflictRelation::cache_key(inst, opts));
  // A stale file under the current key's name is rejected by its embedded key.
  const auto moved_file = relation_cache_file(dir, ConflictRelation::cache_key(moved, opts));
  std::filesystem::copy_file(file, moved_file, std::filesystem::copy_options::overwrite_existing);
  const auto stale = load_or_build_relation(moved, opts, cache);
  CHECK(stale.cache == CacheOutcome::Rebuilt);
  CHECK(stale.cache_problem == "stale (key mismatch)");
}

TEST_CASE("a relation made from stored bits is checked against the instance's sizes",
          "[model][conflict][cache][fast]") {
  const Instance inst = Instance::load(test::source_path("tests/data/tiny.json"));
  const ConflictOptions opts;
  const ConflictRelation built(inst, opts);
  const ConflictRelation::Layout layout = ConflictRelation::layout(inst, opts);
  CHECK(layout.dense == built.dense());
  CHECK(layout.states[0] == built.states(0));
  CHECK(layout.states[1] == built.states(1));
  CHECK(layout.row_words == built.row_words());
  CHECK(layout.words() == built.bits().size());

  const auto copy = ConflictRelation::from_cached_bits(inst, opts, built.bits(), 0.5);
  CHECK(copy->build_seconds() == 0.5);
  CHECK(copy->bits() == built.bits());
  for (const ArmState a : all_states(inst.nodes(0).size()))
    for (const ArmState b : all_states(inst.nodes(1).size()))
      CHECK(copy->conflict(a, b) == built.conflict(a, b));

  auto shorter = built.bits();
  shorter.pop_back();
  CHECK_THROWS_AS(ConflictRelation::from_cached_bits(inst, opts, shorter, 0.0),
                  std::invalid_argument);
  ConflictOptions on_demand = opts;
  on_demand.dense_limit = 0;
  CHECK_FALSE(ConflictRelation::layout(inst, on_demand).dense);
  CHECK_THROWS_AS(ConflictRelation::from_cached_bits(inst, on_demand, built.bits(), 0.0),
                  std::invalid_argument);
  ConflictOptions bad = opts;
  bad.tolerance_mm = 0.0;
  CHECK_THROWS_AS(ConflictRelation::layout(inst, bad), std::invalid_argument);
}
