// Hand-made timed-event cases (model.md 4a), JSON errors, and the `duet coordinate` CLI.
#include <sys/wait.h>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "core/limits.hpp"
#include "core/rng.hpp"
#include "solvers/timing/coordination.hpp"
#include "solvers/timing/milp.hpp"
#include "tests/support.hpp"
#include "tests/timing/brute_force.hpp"

using namespace duet;

namespace {

TimedEventProblem make(std::vector<double> a, std::vector<double> b, TimedEventConflicts c) {
  return TimedEventProblem(std::move(a), std::move(b), std::move(c));
}

// Solves with all three methods, checks they agree and that the exact schedule is valid;
// returns the exact makespan (+inf when infeasible).
double solve_all(const TimedEventProblem& p) {
  const auto e = solve_timed_event_exact(p);
  const auto bf = brute_force(p);
  const auto mi = solve_timed_event_milp(p);
  INFO(p.to_json().dump());
  REQUIRE(e.status == bf.status);
  REQUIRE(mi.status == e.status);
  if (e.status == SolveStatus::Infeasible) return std::numeric_limits<double>::infinity();
  REQUIRE(e.status == SolveStatus::Optimal);
  const auto err = check_schedule(p, e);
  INFO((err ? *err : std::string("ok")));
  REQUIRE(!err);
  REQUIRE(std::abs(bf.makespan - e.makespan) < 1e-9);
  REQUIRE(std::abs(mi.makespan - e.makespan) < 1e-6);
  return e.makespan;
}

}  // namespace

TEST_CASE("timed-event: no conflicts gives the longer chain", "[timing][fast]") {
  CHECK(solve_all(make({2, 3}, {4}, {})) == Approx(5));
  CHECK(solve_all(make({}, {4, 1}, {})) == Approx(5));
  CHECK(solve_all(make({0, 0}, {0}, {})) == Approx(0));
}

TEST_CASE("timed-event: touching intervals are allowed", "[timing][fast]") {
  TimedEventConflicts c;
  c.op_op = {{1, 1}};
  const auto p = make({2}, {3}, c);
  CHECK(solve_all(p) == Approx(5));
  // A's op [0, 2] then B's op [2, 5]: touching at 2 satisfies e_1 <= u_1.
  TimedEventSchedule s{SolveStatus::Optimal, 5.0, {0.0}, {2.0}};
  CHECK(!check_schedule(p, s));
  s.start_b = {1.999};
  s.makespan = 4.999;
  CHECK(check_schedule(p, s));  // overlapping by 0.001 is a violation
  // Zero-duration op at the instant B starts (time 0) touches B's op: allowed.
  CHECK(solve_all(make({0}, {2}, c)) == Approx(2));
  // Both pass conflicting points at the same instant without waiting: allowed.
  TimedEventConflicts pp;
  pp.point_point = {{1, 1}};
  CHECK(solve_all(make({1, 1}, {1, 1}, pp)) == Approx(2));
}

TEST_CASE("timed-event: a point conflict can forbid waiting at a point", "[timing][fast]") {
  TimedEventConflicts c;
  c.op_op = {{2, 1}};
  // Without point conflicts A waits at point 1 (or 0) while B moves: makespan 3.
  CHECK(solve_all(make({1, 1}, {2}, c)) == Approx(3));
  c.point_op = {{1, 1}};  // A may not wait at point 1 during B's op: it waits at 0 instead
  CHECK(solve_all(make({1, 1}, {2}, c)) == Approx(3));
  c.point_op = {{0, 1}, {1, 1}};  // nor at point 0: A must finish first
  CHECK(solve_all(make({1, 1}, {2}, c)) == Approx(4));
  const auto s = solve_timed_event_exact(make({1, 1}, {2}, c));
  REQUIRE(s.status == SolveStatus::Optimal);
  CHECK(s.start_b[0] >= 2.0 - 1e-12);
}

TEST_CASE("timed-event: conflicts at the start and end points", "[timing][fast]") {
  TimedEventConflicts c;
  c.point_point = {{0, 0}};  // one arm must leave at time 0: both do
  CHECK(solve_all(make({1}, {1}, c)) == Approx(1));
  c = {};
  c.point_op = {{1, 1}};  // B's op must end before A reaches its end point
  CHECK(solve_all(make({1}, {3}, c)) == Approx(3));
  c.point_point = {{0, 1}};  // ... and A must leave home before B arrives at its end
  CHECK(solve_all(make({1}, {3}, c)) == Approx(3));
  // point_point at (n, m): both stay at their end points forever.
  CHECK(std::isinf(solve_all(make({1, 2}, {3}, {{}, {}, {}, {{2, 1}}}))));
}

TEST_CASE("timed-event: deadlocks are infeasible", "[timing][fast]") {
  // Each arm may leave home only when the other has (s_1 <= u_1 and u_1 <= s_1), and the two
  // operations must not overlap: nobody can go first.
  TimedEventConflicts c;
  c.op_op = {{1, 1}};
  c.point_op = {{0, 1}};
  c.op_point = {{1, 0}};
  CHECK(std::isinf(solve_all(make({1}, {1}, c))));
  // A can be neither at home nor at its end while B moves.
  TimedEventConflicts d;
  d.point_op = {{0, 1}, {1, 1}};
  CHECK(std::isinf(solve_all(make({1}, {3}, d))));
  // Zero-duration versions of the same: instants strictly inside the other's op still count.
  CHECK(std::isinf(solve_all(make({0}, {3}, d))));
  CHECK(solve_all(make({0}, {0}, d)) == Approx(0));
}

TEST_CASE("timed-event: zero-duration operations against waiting intervals", "[timing][fast]") {
  TimedEventConflicts c;
  c.op_point = {{2, 1}};  // A's zero op 2 must not happen while B waits at point 1
  c.op_op = {{1, 2}};
  const double mk = solve_all(make({1, 0, 1}, {1, 1}, c));
  CHECK(mk >= 2.0);
  TimedEventConflicts d;
  d.op_op = {{1, 1}};  // A's instant op may sit exactly at B's op start or end
  CHECK(solve_all(make({0, 1}, {2}, d)) == Approx(2));
}

TEST_CASE("timed-event: validation and JSON", "[timing][fast]") {
  auto err = [](const std::string& text) -> std::string {
    try {
      parse_timed_event_problem(text);
    } catch (const TimedEventError& e) {
      return e.what();
    }
    return "";
  };
  CHECK(err(R"({"A":[1,2],"B":[1],"conflicts":{"op_op":[[1,1],[3,1]]}})") ==
        "conflicts.op_op[1]: operation index 3 of A out of range 1..2");
  CHECK(err(R"({"A":[1,2],"B":[1],"conflicts":{"point_op":[[0,0]]}})") ==
        "conflicts.point_op[0]: operation index 0 of B out of range 1..1");
  CHECK(err(R"({"A":[1,2],"B":[1],"conflicts":{"point_point":[[3,0]]}})") ==
        "conflicts.point_point[0]: point index 3 of A out of range 0..2");
  CHECK(err(R"({"A":[1,-2],"B":[1]})") == "A[1]: duration must be in [0, 1e7] s (got -2)");
  // Issue 11: 1e99 made the MILP answer "infeasible", 1.7976931348623157e308 aborted inside CLP,
  // 1e999 gave a raw "[json.exception.out_of_range.406]".
  CHECK(err(R"({"A":[1e99],"B":[1],"conflicts":{"op_op":[[1,1]]}})") ==
        "A[0]: duration must be in [0, 1e7] s (got 1e+99)");
  CHECK(err(R"({"A":[1.7976931348623157e308],"B":[1],"conflicts":{"op_op":[[1,1]]}})")
            .rfind("A[0]: duration must be in [0, 1e7] s", 0) == 0);
  CHECK(err(R"({"A":[1e999],"B":[1]})") ==
        "problem: A[0]: number 1e999 is out of range (line 1, column 12)");
  CHECK(err(R"({"A":[1],"B":[1],"A":[2]})") == "problem: duplicate key \"A\" at the top level");
  CHECK(err(R"({"A":[1],"B":[1],"conflicts":{"op_op":[[18446744073709551615,1]]}})") ==
        "conflicts.op_op[0]: index 18446744073709551615 out of range");
  CHECK(err("{\"A\":[1],\"B\":[1],\"conflicts\":" + std::string(100000, '['))
            .find("nested deeper than 64 levels") != std::string::npos);
  CHECK(err(R"({"A":[1e7],"B":[0]})").empty());
  CHECK(err(R"({"A":"x","B":[1]})") == "A: expected an array of durations");
  CHECK(err(R"({"A":[1],"B":[true]})") == "B[0]: expected a number, got boolean");
  CHECK(err(R"({"A":[1]})") == "B: missing (the durations of chain B)");
  CHECK(err(R"({"A":[1],"B":[1],"conflicts":{"opop":[]}})").find("unknown list \"opop\"") !=
        std::string::npos);
  CHECK(err(R"({"A":[1],"B":[1],"conflicts":{"op_op":[[1.5,1]]}})").find("integer") !=
        std::string::npos);
  CHECK(err(R"({"A":[1],"B":[1],"conflicts":{"op_op":[[1]]}})") ==
        "conflicts.op_op[0]: expected a pair [i, j]");
  CHECK(err(R"({"A":[1],"B":[1],"conflicts":[]})") ==
        "conflicts: expected an object of conflict lists");
  CHECK(err(R"({"A":[1],"B":[1],"extra":1})").find("unknown key \"extra\"") != std::string::npos);
  CHECK(err(R"({"A":[1],)").rfind("problem: malformed JSON", 0) == 0);
  CHECK(err("[]").rfind("problem:", 0) == 0);
  for (const auto& e : {err(R"({"A":[1],)"), err(R"({"A":"x","B":[1]})")})
    CHECK(e.find('\n') == std::string::npos);
  CHECK_THROWS_AS(TimedEventProblem({std::numeric_limits<double>::infinity()}, {}, {}),
                  TimedEventError);
  CHECK_THROWS_AS(TimedEventProblem({std::nan("")}, {}, {}), TimedEventError);
  // Missing lists are empty; round trip; duplicates removed.
  const auto p =
      parse_timed_event_problem(R"({"A":[1,0.5],"B":[2],"conflicts":{"op_op":[[2,1],[1,1],[2,1]],
      "point_point":[[0,1]]}})");
  CHECK(p.conflicts().op_op.size() == 2);
  CHECK(p.has(ConflictKind::OpOp, 2, 1));
  CHECK(!p.has(ConflictKind::PointOp, 2, 1));
  CHECK(p.conflicts().point_op.empty());
  CHECK(TimedEventProblem::from_json(p.to_json()) == p);
  CHECK(parse_timed_event_problem(R"({"A":[],"B":[]})").n() == 0);
}

TEST_CASE("timed-event: check_schedule reports the first violation", "[timing][fast]") {
  TimedEventConflicts c;
  c.point_op = {{1, 1}};
  const auto p = make({1, 1}, {2}, c);
  TimedEventSchedule s{SolveStatus::Optimal, 3.0, {0.0, 2.0}, {0.0}};  // A waits at 1 during B's op
  const auto e = check_schedule(p, s);
  REQUIRE(e);
  CHECK(e->rfind("point_op (1, 1)", 0) == 0);
  s.start_a = {0.5, 0.9};
  CHECK(check_schedule(p, s)->rfind("chain A", 0) == 0);
  s.start_a = {2.0};
  CHECK(check_schedule(p, s));                         // wrong size
  s = {SolveStatus::Optimal, 3.0, {1.0, 2.0}, {0.0}};  // B's op done when A reaches point 1
  CHECK(!check_schedule(p, s));
  s.makespan = 2.5;
  CHECK(check_schedule(p, s)->rfind("makespan", 0) == 0);
}

namespace {

struct Run {
  int code;
  std::string out;
};

Run run_cli(const std::string& args) {
  const std::string cmd = std::string(DUET_BINARY) + " " + args + " 2>/dev/null";
  FILE* pipe = popen(cmd.c_str(), "r");
  REQUIRE(pipe);
  std::string out;
  char buf[4096];
  std::size_t got = 0;
  while ((got = std::fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, got);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

std::string data(const char* name) {
  return std::string(DUET_SOURCE_DIR) + "/tests/data/timing/" + name;
}

}  // namespace

TEST_CASE("duet coordinate end to end", "[timing][fast]") {
  for (const char* method : {"exact", "milp"}) {
    const auto r =
        run_cli("coordinate " + data("blocked_wait.json") + " --json --method " + method);
    REQUIRE(r.code == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j.at("status") == "optimal");
    CHECK(j.at("makespan").get<double>() == Approx(4));
    const auto p = parse_timed_event_problem(std::string(
        R"({"A": [1, 1], "B": [2], "conflicts": {"op_op": [[2, 1]], "point_op": [[0, 1], [1, 1]]}})"));
    TimedEventSchedule s{SolveStatus::Optimal, j.at("makespan").get<double>(),
                         j.at("start").at("A").get<std::vector<double>>(),
                         j.at("start").at("B").get<std::vector<double>>()};
    CHECK(!check_schedule(p, s, 1e-6));
  }
  for (const char* f : {"deadlock.json", "end_conflict.json"}) {
    const auto r = run_cli(std::string("coordinate ") + data(f) + " --json");
    CHECK(r.code == 3);
    CHECK(nlohmann::json::parse(r.out) == nlohmann::json{{"status", "infeasible"}});
  }
  const auto text = run_cli("coordinate " + data("blocked_wait.json"));
  CHECK(text.code == 0);
  CHECK(text.out.find("makespan: 4") != std::string::npos);
  CHECK(run_cli("coordinate " + data("bad_index.json")).code == 1);
  CHECK(run_cli("coordinate " + data("bad_syntax.json")).code == 1);
  CHECK(run_cli("coordinate " + data("missing.json")).code == 1);
  CHECK(run_cli("coordinate " + data("blocked_wait.json") + " --method nope").code != 0);
}

TEST_CASE("the MILP refuses horizons its tolerances cannot time; the exact method does not",
          "[timing]") {
  // Found by fuzzing: with durations 1e99 and 1 the MILP's bounds lost the 1 and CBC answered
  // "infeasible" for a problem whose optimum is 1e99 + 1. Above kMilpMaxHorizon it refuses.
  TimedEventConflicts c;
  c.op_op = {{1, 1}};
  const TimedEventProblem big({2e6}, {1.0}, c);
  REQUIRE(milp_precision_problem(big).has_value());
  CHECK_THROWS_AS(solve_timed_event_milp(big), UsageError);
  const auto exact = solve_timed_event_exact(big);
  CHECK(exact.status == SolveStatus::Optimal);
  CHECK(exact.makespan == Approx(2e6 + 1.0));
  // Just inside the limit the MILP still agrees with the exact method.
  const TimedEventProblem inside({9e5}, {1.0}, c);
  CHECK_FALSE(milp_precision_problem(inside).has_value());
  const auto milp = solve_timed_event_milp(inside);
  CHECK(milp.status == SolveStatus::Optimal);
  CHECK(milp.makespan == Approx(solve_timed_event_exact(inside).makespan).epsilon(1e-9));
}

TEST_CASE("a timed-event problem beyond the size limit is refused before it is allocated",
          "[timing]") {
  // Found by fuzzing: 20 000 operations a chain asked for one 4e8-byte allocation (and
  // (n + 1) * (m + 1) overflowed an int in the exact method beyond 46 340 a chain).
  const std::vector<double> ones(20'000, 1.0);
  try {
    const TimedEventProblem p(ones, ones, {});
    FAIL("accepted a problem of 20000 x 20000 operations");
  } catch (const TimedEventError& e) {
    const std::string what = e.what();
    CHECK(what.find("20000 x 20000") != std::string::npos);
    CHECK(what.find(std::to_string(limits::kMaxTimedEventCells)) != std::string::npos);
  }
  const std::vector<double> fits(3'000, 1.0);
  CHECK_NOTHROW(TimedEventProblem(fits, fits, {}));
}

TEST_CASE("coordinate honours --time-limit with either method", "[timing]") {
  // Found by a hostile run: 2 000 x 2 000 operations with 1 % conflicts had no answer in 30 s
  // (the exact method took no limit). A 1 500 x 1 500 problem needs a few seconds here.
  Rng rng(3);
  const int n = 1500;
  std::vector<double> a(n), b(n);
  for (auto* chain : {&a, &b})
    for (double& d : *chain) d = 0.1 + 0.9 * rng.uniform();
  TimedEventConflicts c;
  for (ConflictKind kind :
       {ConflictKind::OpOp, ConflictKind::PointOp, ConflictKind::OpPoint, ConflictKind::PointPoint})
    for (int i = 1; i <= n; ++i)
      for (int j = 1; j <= n; ++j)
        if (rng.uniform() < 0.0025) c.list(kind).push_back({i, j});
  const std::string file = duet::test::temp_dir("coordinate-limit") + "/big.json";
  std::ofstream(file) << TimedEventProblem(a, b, c).to_json().dump();
  for (const char* method : {"exact", "milp"}) {
    INFO(method);
    const double limit = 0.3;
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = run_cli("coordinate " + file + " --json --time-limit 0.3 --method " + method);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    CHECK(wall <= 1.05 * limit + 0.5 + 0.3);  // + 0.3 s for starting the process
    if (r.code == 3)
      CHECK(nlohmann::json::parse(r.out)["status"] == "time_limit");
    else
      CHECK(r.code == 0);  // a machine fast enough to finish in time
  }
}
