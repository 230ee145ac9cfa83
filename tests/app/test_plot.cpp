// The SVG figures of duet plot (app/plot) and the plot command.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "model/conflict.hpp"
#include "model/plan_file.hpp"
#include "model/problem_builder.hpp"
#include "solvers/timing/coordination.hpp"
#include "tests/support.hpp"
#include "viz/figures.hpp"
#include "viz/svg.hpp"

namespace {

using namespace duet;

std::size_t count(const std::string& s, const std::string& sub) {
  std::size_t n = 0;
  for (auto p = s.find(sub); p != std::string::npos; p = s.find(sub, p + sub.size())) ++n;
  return n;
}

// Starts with <svg, ends with </svg>, and <g / <svg / <text open as often as they close.
void check_well_formed(const std::string& svg) {
  REQUIRE(svg.rfind("<svg", 0) == 0);
  std::string tail = svg;
  while (!tail.empty() && std::isspace(static_cast<unsigned char>(tail.back()))) tail.pop_back();
  CHECK(tail.size() >= 6);
  CHECK(tail.substr(tail.size() - 6) == "</svg>");
  CHECK(count(svg, "<g ") + count(svg, "<g>") == count(svg, "</g>"));
  CHECK(count(svg, "<svg") == count(svg, "</svg>"));
  CHECK(count(svg, "<text") == count(svg, "</text>"));
  CHECK(count(svg, "<title>") == count(svg, "</title>"));
  CHECK(count(svg, "<") == count(svg, ">"));
}

// tiny.json: A (left) serves 1, B (right) serves 0, 3, 5, 4 and then 2 on A's side.
struct TinyCase {
  Instance instance = Instance::load(test::source_path("tests/data/tiny.json"));
  Plan plan{2};
  TinyCase() {
    auto task = [&](int id) { return instance.task_index(id); };
    plan.tasks[0] = {task(1)};
    plan.tasks[1] = {task(0), task(3), task(5), task(4), task(2)};
    validate_plan(instance, plan);
  }
  // A runs first, B starts when A is back home.
  Schedule sequential() const {
    std::vector<double> sa, sb;
    double t = 0.0;
    for (const auto& op : operation_chain(instance, 0, plan.tasks[0])) {
      sa.push_back(t);
      t += op.end - op.start;
    }
    for (const auto& op : operation_chain(instance, 1, plan.tasks[1])) {
      sb.push_back(t);
      t += op.end - op.start;
    }
    return schedule_from_starts(instance, plan, sa, sb);
  }
};

}  // namespace

TEST_CASE("svg writer escapes text and formats numbers compactly", "[app][fast]") {
  CHECK(viz::escape("a<b & \"c\" 'd'>") == "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;");
  CHECK(viz::num(1.5) == "1.5");
  CHECK(viz::num(2.0) == "2");
  CHECK(viz::num(-0.0001) == "0");
  CHECK(viz::nice_step(100.0, 10) == Approx(10.0));
  CHECK(viz::nice_step(23.4, 12) == Approx(2.0));
  viz::Svg svg(10, 10);
  svg.open_group({{"class", "x"}});
  svg.text(1, 2, "<&>");
  const std::string s = svg.str();  // the open group is closed
  check_well_formed(s);
  CHECK(s.find("&lt;&amp;&gt;") != std::string::npos);
}

TEST_CASE("cell figure: every task id, one tool path per arm, step numbers", "[app]") {
  const TinyCase c;
  const std::string svg = viz::cell_figure(c.instance, &c.plan);
  check_well_formed(svg);
  for (const auto& t : c.instance.tasks())
    CHECK(count(svg, "class=\"task-id\">" + std::to_string(t.id) + "</text>") == 1);
  CHECK(count(svg, "class=\"toolpath\"") == 2);
  CHECK(count(svg, "class=\"toolpath\" data-arm=\"A\"") == 1);
  CHECK(count(svg, "class=\"toolpath\" data-arm=\"B\"") == 1);
  CHECK(count(svg, "class=\"step\"") == 6);
  CHECK(count(svg, "class=\"step\">4</text>") == 1);  // B's fourth task
  CHECK(count(svg, "class=\"arm-home\"") == 2);
  CHECK(svg.find("<script") == std::string::npos);
  CHECK(svg.find("href") == std::string::npos);

  // Without a plan: the tasks and reach regions, no paths.
  const std::string bare = viz::cell_figure(c.instance, nullptr);
  check_well_formed(bare);
  CHECK(count(bare, "class=\"toolpath\"") == 0);
  CHECK(count(bare, "class=\"task-id\"") == 6);
}

TEST_CASE("reach mask agrees with the instance's reachability of its tasks", "[app]") {
  const TinyCase c;
  for (int t = 0; t < c.instance.num_tasks(); ++t) {
    const int mask = viz::reach_mask(c.instance, c.instance.tasks()[t].point);
    for (int a = 0; a < 2; ++a) {
      if (!c.instance.tasks()[t].allowed[a]) continue;
      CHECK(((mask >> a) & 1) == (c.instance.nodes(a).node_of_task[t] >= 0 ? 1 : 0));
    }
  }
}

TEST_CASE("gantt figure: one rectangle per operation, waits, makespan", "[app]") {
  const TinyCase c;
  const Schedule s = c.sequential();
  const std::string svg = viz::gantt_figure(c.instance, s);
  check_well_formed(svg);
  const std::size_t ops = s.ops[0].size() + s.ops[1].size();
  CHECK(count(svg, "class=\"op move\"") + count(svg, "class=\"op work\"") == ops);
  // A waits after its last operation, B before its first.
  CHECK(count(svg, "class=\"wait\"") == 2);
  CHECK(count(svg, "class=\"makespan\"") == 1);
  char ms[32];
  std::snprintf(ms, sizeof ms, "%.3f s", s.makespan);
  CHECK(svg.find(std::string("makespan ") + ms) != std::string::npos);
}

TEST_CASE("coordination path: elapsed busy times at every event", "[app]") {
  const TimedEventProblem p({1.0, 2.0}, {3.0}, {});
  TimedEventSchedule s;
  s.status = SolveStatus::Feasible;
  s.start_a = {0.0, 2.0};  // A waits 1 s at point 1
  s.start_b = {0.5};
  s.makespan = 4.0;
  const auto path = viz::coordination_path(p, s);
  // Events: 0, 0.5 (B starts), 1 (A arrives at point 1), 2 (A leaves), 3.5 (B done), 4.
  const std::vector<std::pair<double, double>> expected{{0.0, 0.0}, {0.5, 0.0}, {1.0, 0.5},
                                                        {1.0, 1.5}, {2.5, 3.0}, {3.0, 3.0}};
  REQUIRE(path.size() == expected.size());
  for (std::size_t k = 0; k < path.size(); ++k) {
    CHECK(path[k].first == Approx(expected[k].first));
    CHECK(path[k].second == Approx(expected[k].second));
  }
  s.start_a.pop_back();
  CHECK_THROWS_AS(viz::coordination_path(p, s), std::invalid_argument);
}

TEST_CASE("coordination figure: one obstacle element per listed conflict", "[app]") {
  const TinyCase c;
  const ConflictRelation rel(c.instance, ConflictOptions{});
  const TimedEventProblem p = timed_event_problem(c.instance, rel, c.plan);
  REQUIRE(p.conflicts().size() > 0);
  const TimedEventSchedule s = CoordinationSolver().solve(p);
  REQUIRE(s.has_schedule());
  const std::string svg = viz::coordination_figure(p, &s);
  check_well_formed(svg);
  const auto& k = p.conflicts();
  CHECK(count(svg, "class=\"obstacle ") == k.size());
  CHECK(count(svg, "class=\"obstacle op_op\"") == k.op_op.size());
  CHECK(count(svg, "class=\"obstacle point_op\"") == k.point_op.size());
  CHECK(count(svg, "class=\"obstacle op_point\"") == k.op_point.size());
  CHECK(count(svg, "class=\"obstacle point_point\"") == k.point_point.size());
  CHECK(count(svg, "class=\"schedule-path\"") == 1);
  CHECK(count(viz::coordination_figure(p, nullptr), "class=\"schedule-path\"") == 0);

  // Hand-made problem with every kind.
  TimedEventConflicts hand;
  hand.op_op = {{1, 1}, {2, 2}};
  hand.point_op = {{1, 2}};
  hand.op_point = {{2, 1}};
  hand.point_point = {{0, 2}, {2, 0}};
  const TimedEventProblem q({1.0, 2.0}, {2.0, 1.0}, hand);
  const std::string hs = viz::coordination_figure(q, nullptr);
  check_well_formed(hs);
  CHECK(count(hs, "class=\"obstacle ") == 6);
}

TEST_CASE("plot command writes the SVG and fails cleanly on a bad plan file", "[app][fast]") {
  const TinyCase c;
  const ConflictRelation rel(c.instance, ConflictOptions{});
  const TimedEventProblem p = timed_event_problem(c.instance, rel, c.plan);
  const TimedEventSchedule ts = CoordinationSolver().solve(p);
  REQUIRE(ts.has_schedule());
  PlanFile file;
  file.plan = c.plan;
  file.schedule = schedule_from_starts(c.instance, c.plan, ts.start_a, ts.start_b);
  file.timing = "exact-async";
  const std::string dir = test::temp_dir("plot");
  const std::string plan_path = dir + "/plan.json";
  std::ofstream(plan_path) << plan_to_json(c.instance, file).dump(2);
  const std::string tiny = test::source_path("tests/data/tiny.json");
  const std::string base = "plot " + tiny + " " + plan_path + " --no-cache --out ";

  const auto all = test::run_duet(base + dir + "/all.svg");
  INFO(all.err);
  REQUIRE(all.exit_code == 0);
  const std::string s_all = test::read_text(dir + "/all.svg");
  check_well_formed(s_all);
  CHECK(count(s_all, "class=\"toolpath\"") == 2);
  CHECK(count(s_all, "class=\"makespan\"") == 1);

  for (const std::string kind : {"cell", "gantt", "coordination"}) {
    INFO(kind);
    const auto r = test::run_duet(base + dir + "/" + kind + ".svg --kind " + kind);
    CHECK(r.exit_code == 0);
    const std::string s = test::read_text(dir + "/" + kind + ".svg");
    check_well_formed(s);
    if (kind == "coordination") {
      CHECK(count(s, "class=\"obstacle ") == p.conflicts().size());
      CHECK(count(s, "class=\"schedule-path\"") == 1);
    }
  }

  auto fails = [&](const std::string& plan, const std::string& needle) {
    INFO(plan);
    const auto r = test::run_duet("plot " + tiny + " " + plan + " --out " + dir + "/bad.svg");
    CHECK(r.exit_code == 1);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.err.find(needle) != std::string::npos);
    CHECK(!std::filesystem::exists(dir + "/bad.svg"));
  };
  fails(dir + "/missing.json", "cannot read");
  std::ofstream(dir + "/syntax.json") << "{\"sequences\": [1,\n 2";
  fails(dir + "/syntax.json", "malformed JSON");
  std::ofstream(dir + "/shape.json")
      << R"({"sequences": {"A": [2], "B": [999]}, "schedule": {"A": [], "B": []}})";
  fails(dir + "/shape.json", "999");
  CHECK(test::run_duet("plot " + tiny + " " + plan_path + " --out " + dir + "/x.svg --kind pie")
            .exit_code != 0);
}

TEST_CASE("plot: the Gantt time axis is bounded whatever the span", "[app]") {
  // Issue 11: a makespan of 1.7976931348623157e308 made the tick loop run until memory ran
  // out (hi + 1e-9 * step overflowed to infinity). The figure is drawn, with a bounded axis.
  const Instance tiny = Instance::load(test::source_path("tests/data/tiny.json"));
  for (const double span : {std::numeric_limits<double>::max(), 1e300, 1e12, 1e-300}) {
    INFO(span);
    Schedule s(2);
    s.makespan = span;
    const std::string svg = viz::gantt_figure(tiny, s);
    check_well_formed(svg);
    CHECK(svg.size() < 100000);
  }
}
