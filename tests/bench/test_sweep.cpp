// Sweeps as a library: the spec's expansion and its errors, one run's record, resuming, and the
// report's checks (plans verified again, bounds against makespans).
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "bench/record.hpp"
#include "bench/report.hpp"
#include "bench/run.hpp"
#include "bench/spec.hpp"
#include "core/errors.hpp"
#include "core/files.hpp"
#include "tests/support.hpp"

using duet::test::read_text;
using duet::test::source_path;
using nlohmann::json;
namespace sw = duet::bench;

namespace {

json small_spec() {
  return {{"name", "unit"},
          {"instances",
           {{{"file", source_path("tests/data/tiny.json")}},
            {{"generate", "random --tasks 6..7 --seed 1..2"}}}},
          {"methods",
           {{{"name", "ga"}, {"solve", {{"method", "sync-ga"}, {"generations", 3}}}},
            {{"name", "lp"}, {"bound", {{"branch_and_cut", false}, {"iterations", 200}}}}}},
          {"seeds", "1..2"},
          {"time_limits", {20}}};
}

std::string write_spec(const std::string& dir, const json& spec) {
  const std::string path = dir + "/spec.json";
  duet::write_file_atomic(path, spec.dump(2));
  return path;
}

// The message of the InputError that `f` throws ("" when it throws none).
template <class F>
std::string input_error(F f) {
  try {
    f();
  } catch (const duet::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("sweep ranges and generator calls expand in order, with stable ids", "[sweep][fast]") {
  CHECK(sw::expand_range("3", "f") == std::vector<std::uint64_t>{3});
  CHECK(sw::expand_range("2..4", "f") == std::vector<std::uint64_t>{2, 3, 4});
  for (const char* bad : {"4..2", "a..3", "1..", "-1", "1.5", ""})
    CHECK_THROWS_AS(sw::expand_range(bad, "f"), duet::InputError);

  const sw::Sweep s = sw::expand_spec(small_spec(), "");
  REQUIRE(s.instances.size() == 5);  // tiny, then random 6 and 7 tasks x seeds 1 and 2
  CHECK(s.instances[0].name == "tiny");
  CHECK(s.instances[1].name == "random6-s1");
  CHECK(s.instances[2].name == "random6-s2");
  CHECK(s.instances[3].name == "random7-s1");
  CHECK(s.instances[1].tasks == 6);
  REQUIRE(s.jobs.size() == 5 * 2 * 2);
  CHECK(s.jobs[0].id == "tiny.ga.s1.t20");
  CHECK(s.jobs[0].index == 1);
  CHECK(s.jobs.back().index == 20);
  // Another seed and another method extend the sweep; the old jobs keep their ids and
  // definitions (their records stay valid).
  json more = small_spec();
  more["seeds"] = "1..3";
  more["methods"].push_back({{"name", "memetic"}, {"solve", {{"method", "memetic"}}}});
  const sw::Sweep t = sw::expand_spec(more, "");
  CHECK(t.jobs.size() == 5 * 3 * 3);
  for (const sw::Job& j : s.jobs) CHECK(t.job(j.id).definition == j.definition);
  // Changing an option changes the definition of that method's jobs only.
  json changed = small_spec();
  changed["methods"][0]["solve"]["generations"] = 4;
  const sw::Sweep u = sw::expand_spec(changed, "");
  CHECK(u.job("tiny.ga.s1.t20").definition != s.job("tiny.ga.s1.t20").definition);
  CHECK(u.job("tiny.lp.s1.t20").definition == s.job("tiny.lp.s1.t20").definition);
  // An edited sweep.json defines other jobs: their definitions are computed again, not trusted.
  json edited = s.to_json();
  edited["methods"][0]["options"]["generations"] = 50;
  CHECK(sw::Sweep::from_json(edited).job("tiny.ga.s1.t20").definition !=
        s.job("tiny.ga.s1.t20").definition);
  edited = s.to_json();
  edited["methods"][0]["kind"] = "annealing";
  CHECK_THROWS_AS(sw::Sweep::from_json(edited), duet::InputError);
  edited = s.to_json();
  edited["instances"][1]["file"] = "../../etc/passwd";
  CHECK_THROWS_AS(sw::Sweep::from_json(edited), duet::InputError);
  // Equal settings written differently are one definition.
  json quoted = small_spec();
  quoted["methods"][0]["solve"]["generations"] = "3";
  CHECK(sw::expand_spec(quoted, "").job("tiny.ga.s1.t20").definition ==
        s.job("tiny.ga.s1.t20").definition);
  // Names that could pass for options are made safe.
  json dash = small_spec();
  dash["instances"][0]["name"] = "--force";
  CHECK(sw::expand_spec(dash, "").instances[0].name == "_-force");
  // The expanded sweep round-trips through sweep.json.
  const sw::Sweep back = sw::Sweep::from_json(s.to_json());
  REQUIRE(back.jobs.size() == s.jobs.size());
  CHECK(back.jobs[7].id == s.jobs[7].id);
  CHECK(back.jobs[7].definition == s.jobs[7].definition);
  CHECK(back.instances[3].fingerprint == s.instances[3].fingerprint);
}

TEST_CASE("sweep spec errors name the field", "[sweep][fast]") {
  auto err = [](json spec) { return input_error([&] { (void)sw::expand_spec(spec, ""); }); };
  json s = small_spec();
  s["colour"] = 1;
  CHECK(err(s) == "spec.colour: unknown field");
  s = small_spec();
  s["methods"][0]["solve"]["gnerations"] = 3;
  CHECK(err(s) == "methods[0].solve.gnerations: unknown option");
  s = small_spec();
  s["methods"][0]["solve"]["generations"] = -1;
  CHECK(err(s).rfind("methods[0].solve.generations: ", 0) == 0);
  s = small_spec();
  s["methods"][0]["solve"]["method"] = "annealing";
  CHECK(err(s).rfind("methods[0].solve.method: ", 0) == 0);
  s = small_spec();
  s["methods"][1]["bound"]["seed"] = 3;
  CHECK(err(s) == "methods[1].bound.seed: is set by the sweep (\"seeds\", \"time_limits\")");
  s = small_spec();
  s["methods"][0]["bound"] = json::object();
  CHECK(err(s).rfind("methods[0]: give exactly one of", 0) == 0);
  s = small_spec();
  s["methods"][1]["name"] = "ga";
  CHECK(err(s) == "methods[1].name: ga appears twice");
  s = small_spec();
  s["instances"].push_back({{"file", source_path("tests/data/tiny.json")}});
  CHECK(err(s).rfind("instances[2]: instance name tiny appears twice", 0) == 0);
  s = small_spec();
  s["instances"][1]["generate"] = "random --tasks many";
  CHECK(err(s).rfind("instances[1].generate: generator call", 0) == 0);
  s = small_spec();
  s["instances"][1]["name"] = "x";  // four instances, one name
  CHECK(err(s).rfind("instances[1].name: names one instance", 0) == 0);
  s = small_spec();
  s["instances"][0]["file"] = "/nonexistent/cell.json";
  CHECK(err(s).rfind("/nonexistent/cell.json: cannot read", 0) == 0);
  s = small_spec();
  s["time_limits"] = {-1};
  CHECK(err(s).rfind("time_limits[0]: ", 0) == 0);
  s = small_spec();
  s["seeds"] = "2..1";
  CHECK(err(s).rfind("seeds: ", 0) == 0);
  s = small_spec();
  s["methods"] = json::array();
  CHECK(err(s) == "methods: expected a non-empty array");
  s = small_spec();
  s["instances"][0]["best_known"] = {{"2", 1.0}};
  CHECK(err(s) == "instances[0].best_known: an object applies to TSPLIB fleets only");
  s = small_spec();
  s["instances"][1]["best_known"] = 3.0;  // four generated instances
  CHECK(err(s).rfind("instances[1].best_known: a number for one instance", 0) == 0);
  s = small_spec();
  s["instances"][0]["best_known"] = "fast";
  CHECK(err(s) == "instances[0].best_known: expected a finite makespan >= 0");
  s = small_spec();
  s["instances"] = {{{"tsplib", source_path("instances/tsplib/eil51.tsp")},
                     {"vehicles", json::array({2u, 3u})},
                     {"best_known", {{"4", 100.0}}}}};
  CHECK(err(s) == "instances[0].best_known.4: no such fleet size");
  s["instances"][0]["best_known"] = {{"3", 159.57}};
  const sw::Sweep fleet = sw::expand_spec(s, "");
  CHECK(!fleet.instances[0].best_known);
  CHECK(fleet.instances[1].best_known == 159.57);
  CHECK(fleet.instances[1].best_known_source.empty());
  // With its provenance: {"value": ..., "source": ...}, a number's errors naming .value.
  s["instances"][0]["best_known"] = {{"2", {{"value", 222.73}, {"source", "literature"}}},
                                     {"3", {{"value", 159.57}, {"source", "duet"}}}};
  const sw::Sweep sourced = sw::expand_spec(s, "");
  CHECK(sourced.instances[0].best_known == 222.73);
  CHECK(sourced.instances[0].best_known_source == "literature");
  CHECK(sourced.instances[1].best_known_source == "duet");
  s["instances"][0]["best_known"] = {{"2", {{"value", "x"}, {"source", "literature"}}}};
  CHECK(err(s) == "instances[0].best_known.2.value: expected a finite makespan >= 0");
  s["instances"][0]["best_known"] = {{"2", {{"value", 1.0}, {"source", ""}}}};
  CHECK(err(s) == "instances[0].best_known.2.source: expected a text of 1 to 40 bytes");
  s["instances"][0]["best_known"] = {{"2", {{"value", 1.0}, {"by", "me"}}}};
  CHECK(err(s).rfind("instances[0].best_known.2.by: ", 0) == 0);
  // A TSPLIB file gets the bound methods only.
  s = small_spec();
  s["instances"] = {{{"tsplib", source_path("instances/tsplib/eil51.tsp")}, {"vehicles", "2..3"}}};
  const sw::Sweep t = sw::expand_spec(s, "");
  CHECK(t.instances.size() == 2);
  CHECK(t.instances[1].name == "eil51-m3");
  CHECK(t.not_applicable == 2);
  CHECK(t.jobs.size() == 2 * 2);
  for (const sw::Job& j : t.jobs) CHECK(t.methods[static_cast<std::size_t>(j.method)].name == "lp");
}

TEST_CASE("sweep run: one verified record per job, skipped when valid, re-run when corrupt",
          "[sweep]") {
  const std::string dir = duet::test::temp_dir("sweep-run");
  const sw::Sweep s = sw::plan_sweep(write_spec(dir, small_spec()), dir + "/d");
  const std::string d = dir + "/d";
  CHECK(std::filesystem::exists(d + "/jobs.txt"));
  CHECK(std::filesystem::exists(d + "/instances/random7-s2.json"));
  const sw::Job& ga = s.job("random7-s2.ga.s2.t20");
  const auto start = std::chrono::steady_clock::now();
  const sw::RunOutcome first = sw::run_job(d, s, ga, {}, duet::Termination::never(), start);
  CHECK_FALSE(first.skipped);
  CHECK(first.reason == "no record");
  CHECK(first.exit_code == 0);
  const json r = json::parse(read_text(sw::record_path(d, ga)));
  CHECK(r["status"] == "feasible");
  CHECK(r["verified"] == true);
  CHECK(r["makespan"].get<double>() > 0);
  CHECK(r["plan"] == "plans/random7-s2.ga.s2.t20.json");
  CHECK(r["seed"] == 2);
  CHECK(r["time_limit"] == 20);
  CHECK(r["instance"]["name"] == "random7-s2");
  CHECK(r["method"]["options"]["generations"] == 3);
  for (const char* key : {"host", "duet_version", "git_commit", "wall_seconds", "cpu_seconds",
                          "peak_memory_mb", "history", "phases", "counters", "started_at"})
    CHECK(r.contains(key));
  CHECK(r["peak_memory_mb"].get<double>() > 1.0);
  std::string why;
  CHECK_FALSE(sw::read_record(d, s, ga, why).is_null());

  const sw::RunOutcome again = sw::run_job(d, s, ga, {}, duet::Termination::never(), start);
  CHECK(again.skipped);

  // A truncated record is rejected and the job runs again, to the same result.
  const std::string text = read_text(sw::record_path(d, ga));
  std::ofstream(sw::record_path(d, ga)) << text.substr(0, text.size() / 2);
  CHECK(sw::read_record(d, s, ga, why).is_null());
  const sw::RunOutcome rerun = sw::run_job(d, s, ga, {}, duet::Termination::never(), start);
  CHECK_FALSE(rerun.skipped);
  CHECK(rerun.reason.find("JSON") != std::string::npos);
  CHECK(rerun.record["makespan"] == r["makespan"]);

  // A record of another definition (the spec changed) is stale, not reused.
  json stale = r;
  stale["definition"] = "0123456789abcdef";
  std::ofstream(sw::record_path(d, ga)) << stale.dump();
  CHECK(sw::read_record(d, s, ga, why).is_null());
  CHECK(why == "the job's definition changed since this record was made");

  // An instance file changed after planning: an error record (never a partial one), exit 1;
  // error records are run again once the cause is gone.
  const std::string inst = d + "/instances/random7-s2.json";
  const std::string original = read_text(inst);
  json cell = json::parse(original);
  cell["tasks"][0]["x"] = cell["tasks"][0]["x"].get<double>() + 1.0;
  std::ofstream(inst) << cell.dump();
  const sw::RunOutcome failed =
      sw::run_job(d, s, ga, {true, false, nullptr}, duet::Termination::never(), start);
  CHECK(failed.exit_code == 1);
  const json e = json::parse(read_text(sw::record_path(d, ga)));
  CHECK(e["status"] == "error");
  CHECK(e["error_kind"] == "input");
  CHECK(e["error"].get<std::string>().find("changed since the sweep was planned") !=
        std::string::npos);
  CHECK(e["makespan"].is_null());
  CHECK_FALSE(sw::read_record(d, s, ga, why).is_null());  // a complete record of a failure
  std::ofstream(inst) << original;
  const sw::RunOutcome fixed = sw::run_job(d, s, ga, {}, duet::Termination::never(), start);
  CHECK_FALSE(fixed.skipped);
  CHECK(fixed.record["status"] == "feasible");

  // A run that fails after its solve (its plan file cannot be written): an error record with no
  // part of the result.
  std::filesystem::remove(sw::plan_path(d, ga));
  std::filesystem::create_directories(sw::plan_path(d, ga));  // a folder where the file goes
  const sw::RunOutcome late =
      sw::run_job(d, s, ga, {true, false, nullptr}, duet::Termination::never(), start);
  CHECK(late.exit_code == 1);
  CHECK(late.record["status"] == "error");
  CHECK(late.record["makespan"].is_null());
  CHECK(late.record["verified"] == false);
  CHECK(late.record["history"].empty());
  std::filesystem::remove(sw::plan_path(d, ga));

  // A bound run on a cell: proven bound, verified tours.
  const sw::RunOutcome lp =
      sw::run_job(d, s, s.job("tiny.lp.s1.t20"), {}, duet::Termination::never(), start);
  CHECK(lp.record["verified"] == true);
  CHECK(lp.record["lower_bound"].get<double>() <= lp.record["upper_bound"].get<double>() + 1e-9);
}

TEST_CASE("sweep report: plans verified again, a bound above a makespan refused", "[sweep]") {
  const std::string dir = duet::test::temp_dir("sweep-report");
  json spec = small_spec();
  spec["instances"] = {{{"file", source_path("tests/data/tiny.json")}}};
  const sw::Sweep s = sw::plan_sweep(write_spec(dir, spec), dir + "/d");
  const std::string d = dir + "/d";
  const auto start = std::chrono::steady_clock::now();
  for (const sw::Job& j : s.jobs)
    REQUIRE(sw::run_job(d, s, j, {}, duet::Termination::never(), start).exit_code == 0);
  sw::Report rep = sw::build_report(d, s);
  CHECK(rep.runs.size() == 4);
  CHECK(rep.missing.empty());
  REQUIRE(rep.instances.size() == 1);
  REQUIRE(rep.instances[0].best_lower);
  CHECK(*rep.instances[0].best_lower <= *rep.instances[0].best_makespan + 1e-9);
  const std::string md = sw::markdown_report(rep, {true, true, true, true});
  CHECK(md.find("| tiny | ga | 2 |") != std::string::npos);
  CHECK(md.find("| tiny | lp | 2 |") != std::string::npos);
  CHECK(sw::runs_csv(rep).find("tiny.ga.s1.t20,tiny,ga,solve,1,20,") != std::string::npos);

  // A record whose bound exceeds a makespan of the same instance: the report refuses it.
  const sw::Job& lp = s.job("tiny.lp.s2.t20");
  const std::string lp_text = read_text(sw::record_path(d, lp));
  json bad = json::parse(lp_text);
  // Above the GA's makespan, below the record's own upper bound: only the makespan refutes it.
  const double ga_makespan =
      json::parse(read_text(sw::record_path(d, s.job("tiny.ga.s1.t20"))))["makespan"];
  bad["lower_bound"] = ga_makespan * 1.001;
  bad["upper_bound"] = ga_makespan * 1.01;
  std::ofstream(sw::record_path(d, lp)) << bad.dump();
  // The other bound run's tours (tiny's optimum) would refute it too: leave that record out.
  const sw::Job& lp1 = s.job("tiny.lp.s1.t20");
  const std::string lp1_text = read_text(sw::record_path(d, lp1));
  std::filesystem::remove(sw::record_path(d, lp1));
  const std::string refused = input_error([&] { (void)sw::build_report(d, s); });
  CHECK(refused.find("records/tiny.lp.s2.t20.json: its lower bound") != std::string::npos);
  CHECK(refused.find("a bound that is no bound") != std::string::npos);
  CHECK(refused.find("found by job tiny.ga.") != std::string::npos);
  std::ofstream(sw::record_path(d, lp)) << lp_text;
  std::ofstream(sw::record_path(d, lp1)) << lp1_text;

  // A best-known value (rounded to 0.01) below a proven bound by more than 0.005: refused too.
  sw::Sweep with_reference = s;
  const double lb = *rep.instances[0].best_lower;
  with_reference.instances[0].best_known = lb - 0.004;  // within the rounding: accepted
  CHECK(sw::build_report(d, with_reference).summary.front().best_known == lb - 0.004);
  with_reference.instances[0].best_known = lb - 0.01;
  const std::string below = input_error([&] { (void)sw::build_report(d, with_reference); });
  CHECK(below.find("exceeds the best-known value") != std::string::npos);

  // A plan changed after its run: the verifier rejects it.
  const sw::Job& ga = s.job("tiny.ga.s1.t20");
  const std::string plan_text = read_text(sw::plan_path(d, ga));
  json plan = json::parse(plan_text);
  auto& ops = plan["schedule"]["A"];
  REQUIRE(ops.size() >= 2);
  ops[1]["start"] = ops[0]["start"];  // overlaps the operation before it
  std::ofstream(sw::plan_path(d, ga)) << plan.dump();
  CHECK(input_error([&] { (void)sw::build_report(d, s); }).find("fails verification") !=
        std::string::npos);
  sw::ReportOptions unchecked;
  unchecked.verify_plans = false;
  CHECK_NOTHROW(sw::build_report(d, s, unchecked));
  std::ofstream(sw::plan_path(d, ga)) << plan_text;

  // Records with fields of the wrong type are rejected as records, never a crash of the reader.
  const std::string ga_text = read_text(sw::record_path(d, ga));
  for (const auto& [key, value] :
       std::vector<std::pair<std::string, json>>{{"format", 1},
                                                 {"host", 5},
                                                 {"verified", "yes"},
                                                 {"peak_memory_mb", "a lot"},
                                                 {"plan", json::array()},
                                                 {"history", {{1, "x"}}}}) {
    INFO(key);
    json t = json::parse(ga_text);
    t[key] = value;
    std::ofstream(sw::record_path(d, ga)) << t.dump();
    std::string why;
    CHECK(sw::read_record(d, s, ga, why).is_null());
    CHECK_FALSE(why.empty());
    CHECK(sw::build_report(d, s).missing.size() == 1);
  }
  std::ofstream(sw::record_path(d, ga)) << ga_text;

  // A missing record is listed, not invented.
  std::filesystem::remove(sw::record_path(d, ga));
  rep = sw::build_report(d, s);
  REQUIRE(rep.missing.size() == 1);
  CHECK(rep.missing[0].first == ga.id);
  CHECK(sw::markdown_report(rep).find("Missing (1 jobs") != std::string::npos);

  // The document block is replaced between its markers, and only there.
  const std::string doc = "a\n<!-- sweep:unit -->\nold\n<!-- /sweep:unit -->\nb\n";
  CHECK(sw::replace_block(doc, "unit", "new\n", "doc") ==
        "a\n<!-- sweep:unit -->\nnew\n<!-- /sweep:unit -->\nb\n");
  CHECK_THROWS_AS(sw::replace_block(doc, "other", "x", "doc"), duet::InputError);

  // The stamp: the records' one commit and the latest run's date; several commits refused.
  sw::Report one = rep;
  REQUIRE_FALSE(one.runs.empty());
  one.commits = {"abc123"};
  one.runs[0].started_at = "2026-12-18T10:00:00Z";
  for (std::size_t k = 1; k < one.runs.size(); ++k) one.runs[k].started_at = "2026-12-17T23:59:59Z";
  const sw::TableStamp st =
      sw::sweep_stamp(one, "scripts/sweep_table.sh x.json --jobs 1 README.md");
  CHECK(st.commit == "abc123");
  CHECK(st.date == "2026-12-18");
  CHECK(sw::stamp_line(st) == "<!-- table:" + one.name +
                                  " commit=abc123 date=2026-12-18 command=\"scripts/sweep_table.sh "
                                  "x.json --jobs 1 README.md\" -->");
  one.commits = {"abc123", "def456"};
  CHECK_THROWS_AS(sw::sweep_stamp(one, "c"), duet::InputError);
  one.commits.clear();
  CHECK_THROWS_AS(sw::sweep_stamp(one, "c"), duet::InputError);
  CHECK_THROWS_AS(sw::stamp_line({"n", "c", "d", "say \"x\""}), duet::InputError);
}

TEST_CASE("sweep layout runs: the written cell's plan verified, its bound kept to its own cell",
          "[sweep]") {
  const std::string dir = duet::test::temp_dir("sweep-layout");
  const json spec = {
      {"name", "lay"},
      {"instances", {{{"file", source_path("tests/data/tiny.json")}}}},
      {"methods",
       {{{"name", "nlopt"},
         {"layout", {{"evaluations", 20}, {"solve_time", 1}, {"space", {{"vary", "bases"}}}}}},
        {{"name", "lp"}, {"bound", {{"branch_and_cut", false}}}}}},
      {"time_limits", {15}}};
  const sw::Sweep s = sw::plan_sweep(write_spec(dir, spec), dir + "/d");
  const std::string d = dir + "/d";
  const auto start = std::chrono::steady_clock::now();
  for (const sw::Job& j : s.jobs)
    REQUIRE(sw::run_job(d, s, j, {}, duet::Termination::never(), start).exit_code == 0);
  const sw::Job& lay = s.job("tiny.nlopt.s1.t15");
  const json r = json::parse(read_text(sw::record_path(d, lay)));
  CHECK(r["verified"] == true);
  CHECK(r["cell"]["file"] == "plans/tiny.nlopt.s1.t15.cell.json");
  const double today = r["layout"]["today"]["makespan"].get<double>();
  CHECK(r["makespan"].get<double>() <= today + 1e-9);  // never slower than today's cell
  // The moved cell is faster than tiny's proven bound (the bound of another cell): the report
  // must not hold one cell's bound against the other's makespan.
  const json lp = json::parse(read_text(sw::record_path(d, s.job("tiny.lp.s1.t15"))));
  REQUIRE(r["makespan"].get<double>() < lp["lower_bound"].get<double>());
  sw::Report rep = sw::build_report(d, s);
  REQUIRE(rep.summary.size() == 2);
  CHECK(rep.summary[0].reduction_mean);
  CHECK(sw::markdown_report(rep).find("| tiny | nlopt | 1 |") != std::string::npos);
  // Its own cell's bound above its makespan is refused; so is today's bound above today's.
  const std::string text = read_text(sw::record_path(d, lay));
  json bad = r;
  bad["lower_bound"] = r["makespan"].get<double>() * 1.01;
  std::ofstream(sw::record_path(d, lay)) << bad.dump();
  CHECK(input_error([&] { (void)sw::build_report(d, s); }).find("a bound that is no bound") !=
        std::string::npos);
  bad = r;
  bad["layout"]["today"]["lower_bound"] = today * 1.01;
  std::ofstream(sw::record_path(d, lay)) << bad.dump();
  CHECK(input_error([&] { (void)sw::build_report(d, s); }).find("a bound that is no bound") !=
        std::string::npos);
  std::ofstream(sw::record_path(d, lay)) << text;
  // A written cell changed after its run is not the cell the plan was verified on.
  const std::string cell_path = sw::cell_path(d, lay);
  json cell = json::parse(read_text(cell_path));
  cell["tasks"][0]["x"] = cell["tasks"][0]["x"].get<double>() + 0.5;
  std::ofstream(cell_path) << cell.dump();
  CHECK(input_error([&] { (void)sw::build_report(d, s); }).find("is not the cell its run solved") !=
        std::string::npos);
}
