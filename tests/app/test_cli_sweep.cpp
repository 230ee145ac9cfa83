// duet sweep end to end: the same small sweep run one job after another, through GNU parallel and
// (test_slurm.cpp) as a Slurm array gives the same records and report, apart from hosts and
// times; a run stopped by SIGTERM writes its best plan, marked interrupted; a run killed in the
// middle leaves nothing behind and the sweep resumes.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/app/sweep_support.hpp"
#include "tests/support.hpp"

using duet::test::read_text;
using duet::test::run_duet;
using duet::test::source_path;
using nlohmann::json;

TEST_CASE("sweep: sequential and GNU parallel runs give the same records and report", "[sweep]") {
  const std::string dir = duet::test::temp_dir("sweep-cli");
  const std::string spec = duet::test::write_sweep_spec(dir);
  for (const char* d : {"seq", "par"}) {
    const auto p = run_duet("sweep plan " + spec + " --out " + dir + "/" + d);
    REQUIRE(p.exit_code == 0);
    CHECK(p.out.find("12 jobs (0 with a valid record)") != std::string::npos);
  }
  const auto seq = run_duet("sweep local " + dir + "/seq --sequential");
  INFO(seq.err);
  REQUIRE(seq.exit_code == 0);
  CHECK(seq.err.find("12 jobs: 12 done") != std::string::npos);
  // Through GNU parallel, four jobs per duet process (each forked after start-up).
  const auto par = run_duet("sweep local " + dir + "/par --jobs 2 --batch 4");
  INFO(par.err);
  REQUIRE(par.exit_code == 0);
  CHECK(std::filesystem::exists(dir + "/par/logs/parallel.joblog"));
  for (const auto& e : std::filesystem::directory_iterator(dir + "/par/records")) {
    const json r = json::parse(read_text(e.path().string()));
    CHECK(r["peak_memory_mb"].get<double>() > 1.0);
    CHECK(r["wall_seconds"].get<double>() < 20.0);
  }
  const auto rerun = run_duet("sweep local " + dir + "/par --jobs 2");
  CHECK(rerun.exit_code == 0);
  CHECK(rerun.err.find("nothing to run: 12 jobs: 12 done") != std::string::npos);
  CHECK(duet::test::deterministic_records(dir + "/seq") ==
        duet::test::deterministic_records(dir + "/par"));
  for (const char* d : {"seq", "par"})
    REQUIRE(run_duet(std::string("sweep report ") + dir + "/" + d + " --csv --figures").exit_code ==
            0);
  CHECK(duet::test::summary_without_times(dir + "/seq") ==
        duet::test::summary_without_times(dir + "/par"));
  CHECK(std::filesystem::exists(dir + "/seq/report/profile.svg"));
  CHECK(std::filesystem::exists(dir + "/seq/report/convergence-tiny.svg"));
  // A second run skips every job; the report's Markdown names every instance and method.
  const auto again = run_duet("sweep run " + dir + "/seq --index 1");
  CHECK(again.exit_code == 0);
  CHECK(again.out.find("skipped, a valid record exists") != std::string::npos);
  const auto md = run_duet("sweep report " + dir + "/seq --markdown");
  REQUIRE(md.exit_code == 0);
  CHECK(md.out.find("| random8-s1-r0.50 | memetic | 2 |") != std::string::npos);
  CHECK(md.out.find("| tiny | lp | 2 |") != std::string::npos);
  // The document block is replaced in place.
  const std::string doc = dir + "/doc.md";
  std::ofstream(doc) << "# t\n<!-- sweep:cli -->\n<!-- /sweep:cli -->\nend\n";
  REQUIRE(run_duet("sweep report " + dir + "/seq --update " + doc).exit_code == 0);
  const std::string updated = read_text(doc);
  CHECK(updated.find("| tiny | ga | 2 |") != std::string::npos);
  CHECK(updated.rfind("<!-- /sweep:cli -->\nend\n") != std::string::npos);

  // Usage errors: one line, exit 2.
  const auto none = run_duet("sweep run " + dir + "/seq");
  CHECK(none.exit_code == 2);
  CHECK(none.err == "duet: usage: --job: give --job ID or --index K\n");
  const auto out_of_range = run_duet("sweep run " + dir + "/seq --index 13");
  CHECK(out_of_range.exit_code == 2);
  CHECK(out_of_range.err.find("--index: 13 is not in 1..12") != std::string::npos);
  const auto no_sweep = run_duet("sweep report " + dir + "/nothing");
  CHECK(no_sweep.exit_code == 1);
  CHECK(no_sweep.err.find("sweep.json: cannot read") != std::string::npos);
}

TEST_CASE("sweep: SIGTERM writes the best plan as interrupted; a killed run resumes", "[sweep]") {
  const std::string dir = duet::test::temp_dir("sweep-stop");
  json spec = {{"name", "stop"},
               {"instances", {{{"generate", "random --tasks 40 --seed 3"}}}},
               {"methods", {{{"name", "memetic"}, {"solve", {{"method", "memetic"}}}}}},
               {"seeds", "1..2"},
               {"time_limits", {8}}};
  std::ofstream(dir + "/spec.json") << spec.dump();
  const std::string d = dir + "/d";
  REQUIRE(run_duet("sweep plan " + dir + "/spec.json --out " + d).exit_code == 0);
  const std::string bin = DUET_BINARY;

  // SIGTERM (a scheduler's time limit) after 2 s of an 8 s run: exit 5, a verified plan.
  const auto t0 = std::chrono::steady_clock::now();
  const int term = std::system(("timeout --preserve-status -s TERM 2 " + bin + " sweep run " + d +
                                " --job random40-s3.memetic.s1.t8 >/dev/null 2>&1")
                                   .c_str());
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(WEXITSTATUS(term) == 5);
  CHECK(took < 6.0);
  const json r = json::parse(read_text(d + "/records/random40-s3.memetic.s1.t8.json"));
  CHECK(r["status"] == "interrupted");
  CHECK(r["interrupted"] == true);
  CHECK(r["verified"] == true);
  CHECK(std::filesystem::exists(d + "/plans/random40-s3.memetic.s1.t8.json"));
  CHECK(run_duet("verify " + d + "/instances/random40-s3.json " + d +
                 "/plans/random40-s3.memetic.s1.t8.json --cache-dir " + d + "/cache")
            .exit_code == 0);

  // SIGKILL in the middle: no record, no plan, no temporary file.
  std::system(("timeout -s KILL 2 " + bin + " sweep run " + d +
               " --job random40-s3.memetic.s2.t8 >/dev/null 2>&1")
                  .c_str());
  CHECK_FALSE(std::filesystem::exists(d + "/records/random40-s3.memetic.s2.t8.json"));
  CHECK_FALSE(std::filesystem::exists(d + "/plans/random40-s3.memetic.s2.t8.json"));
  for (const char* sub : {"/records", "/plans"})
    for (const auto& e : std::filesystem::directory_iterator(d + sub))
      CHECK(e.path().string().find(".tmp") == std::string::npos);
  // Resuming runs the killed job only; the interrupted record is kept.
  const auto resumed = run_duet("sweep local " + d + " --sequential");
  INFO(resumed.err);
  REQUIRE(resumed.exit_code == 0);
  CHECK(resumed.err.find("2 jobs: 1 done, 1 interrupted, 0 failed") != std::string::npos);
  const json k = json::parse(read_text(d + "/records/random40-s3.memetic.s2.t8.json"));
  CHECK(k["status"] == "time_limit");
  CHECK(k["verified"] == true);
  CHECK(json::parse(read_text(d + "/records/random40-s3.memetic.s1.t8.json"))["status"] ==
        "interrupted");
  // The report counts it, and its makespan is a real plan's.
  const auto md = run_duet("sweep report " + d);
  REQUIRE(md.exit_code == 0);
  CHECK(md.out.find("| random40-s3 | memetic | 2 (1 interrupted, 0 failed) |") !=
        std::string::npos);
}

TEST_CASE("sweep slurm writes an array script from the job list", "[sweep][fast]") {
  const std::string dir = duet::test::temp_dir("sweep-sbatch");
  const std::string spec = duet::test::write_sweep_spec(dir);
  REQUIRE(run_duet("sweep plan " + spec + " --out " + dir + "/d").exit_code == 0);
  const auto r = run_duet("sweep slurm " + dir + "/d --throttle 3 --margin 30 --max-array 5");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::string script = read_text(dir + "/d/slurm.sbatch");
  CHECK(script.find("#SBATCH --time=0-00:01:00") != std::string::npos);  // 20 s + 30 s, minutes
  CHECK(script.find("sweep run ") != std::string::npos);
  CHECK(script.find("--index $((SLURM_ARRAY_TASK_ID + ${DUET_SWEEP_OFFSET:-0}))") !=
        std::string::npos);
  // 12 jobs in blocks of 5: three arrays, each throttled.
  CHECK(r.out.find("--array=1-5%3 --export=ALL,DUET_SWEEP_OFFSET=0 ") != std::string::npos);
  CHECK(r.out.find("--array=1-5%3 --export=ALL,DUET_SWEEP_OFFSET=5 ") != std::string::npos);
  CHECK(r.out.find("--array=1-2%3 --export=ALL,DUET_SWEEP_OFFSET=10 ") != std::string::npos);
}

TEST_CASE("sweep runners: paths with spaces, a stop passed on, a refused submission", "[sweep]") {
  const std::string dir = duet::test::temp_dir("sweep-runners") + "/with space";
  std::filesystem::create_directories(dir);
  json spec = {{"name", "runners"},
               {"instances",
                {{{"file", source_path("tests/data/tiny.json")}},
                 {{"generate", "random --tasks 40 --seed 3"}}}},
               {"methods",
                {{{"name", "ga"}, {"solve", {{"method", "sync-ga"}, {"generations", 2}}}},
                 {{"name", "memetic"}, {"solve", {{"method", "memetic"}}}, {"time_limits", {20}}}}},
               {"seeds", {1}}};
  std::ofstream(dir + "/spec.json") << spec.dump();
  const std::string d = dir + "/d";
  const std::string q = "'" + d + "'";
  REQUIRE(run_duet("sweep plan '" + dir + "/spec.json' --out " + q).exit_code == 0);
  // SIGTERM to the runner (not to its process group) reaches the running jobs through GNU
  // parallel: they stop and write their records, marked interrupted; the runner exits 5.
  const auto t0 = std::chrono::steady_clock::now();
  const int code = std::system(("timeout --preserve-status -s TERM 3 " + std::string(DUET_BINARY) +
                                " sweep local " + q + " --jobs 2 >/dev/null 2>&1")
                                   .c_str());
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(WEXITSTATUS(code) == 5);
  CHECK(took < 15.0);  // not the memetic runs' 20 s
  const json r = json::parse(read_text(d + "/records/random40-s3.memetic.s1.t20.json"));
  CHECK(r["status"] == "interrupted");
  CHECK(r["verified"] == true);
  // The same folder through GNU parallel and a batch: spaces in the paths are no problem.
  const auto rest = run_duet("sweep local " + q + " --jobs 2 --batch 2 --rerun-interrupted");
  INFO(rest.err);
  CHECK(rest.exit_code == 0);
  CHECK(rest.err.find("4 jobs: 4 done") != std::string::npos);
  CHECK(run_duet("sweep report " + q + " --csv").exit_code == 0);
  // The Slurm script quotes its paths; a refused submission is an error, not a silent 0.
  const std::string bin = dir + "/bin";
  std::filesystem::create_directories(bin);
  std::ofstream(bin + "/sbatch") << "#!/bin/sh\necho 'sbatch: error: refused' >&2\nexit 1\n";
  std::filesystem::permissions(bin + "/sbatch", std::filesystem::perms::owner_all);
  const int submitted =
      std::system(("PATH='" + bin + "':$PATH " + std::string(DUET_BINARY) + " sweep slurm " + q +
                   " --all --submit --time 60 >/dev/null 2>'" + dir + "/sbatch.err'")
                      .c_str());
  CHECK(WEXITSTATUS(submitted) == 6);  // RunFailure
  CHECK(read_text(dir + "/sbatch.err").find("sbatch exited with 1") != std::string::npos);
  const std::string script = read_text(d + "/slurm.sbatch");
  CHECK(script.find("sweep run '" + d + "' --index") != std::string::npos);
}

namespace {
// A sweep of `duet bound` on eil51 with the given fleet sizes and limit, run in dir/d.
void eil51_bound_sweep(const std::string& dir, const json& vehicles, int seconds) {
  const json spec = {
      {"name", "tsp"},
      {"instances",
       {{{"tsplib", source_path("instances/tsplib/eil51.tsp")}, {"vehicles", vehicles}}}},
      {"methods", {{{"name", "bound"}, {"bound", json::object()}}}},
      {"seeds", 1u},
      {"time_limits", {seconds}}};
  std::ofstream(dir + "/spec.json") << spec.dump();
  REQUIRE(run_duet("sweep plan " + dir + "/spec.json --out " + dir + "/d").exit_code == 0);
  REQUIRE(run_duet("sweep local " + dir + "/d --sequential").exit_code == 0);
}

// scripts/check_mtsplib.py on dir/d (with `flags`): its exit code and output.
std::pair<int, std::string> check_mtsplib(const std::string& dir, const std::string& flags = "") {
  const std::string out = dir + "/check.txt";
  const int code =
      std::system((std::string(DUET_PYTHON3) + " " + source_path("scripts/check_mtsplib.py") + " " +
                   dir + "/d" + flags + " >" + out + " 2>&1")
                      .c_str());
  return {WEXITSTATUS(code), read_text(out)};
}
}  // namespace

TEST_CASE("sweep: TSPLIB bound records re-checked without duet (scripts/check_mtsplib.py)",
          "[sweep]") {
  const std::string dir = duet::test::temp_dir("sweep-mtsplib");
  eil51_bound_sweep(dir, json::array({2u, 7u}), 3);
  auto check = [&] { return check_mtsplib(dir); };
  const auto [ok, text] = check();
  INFO(text);
  CHECK(ok == 0);
  // eil51 with 7 vehicles: the farthest city's round trip is the optimum, re-checked.
  CHECK(text.find(
            "| eil51-m7.bound.s1.t3 | 112.071406 | 112.071406 | round trip: re-checked | ok |") !=
        std::string::npos);
  // A record whose upper bound is not its tours' makespan.
  const std::string path = dir + "/d/records/eil51-m2.bound.s1.t3.json";
  json r = json::parse(read_text(path));
  r["upper_bound"] = r["upper_bound"].get<double>() * 0.999;
  std::ofstream(path) << r.dump();
  const auto [bad, bad_text] = check();
  CHECK(bad == 1);
  CHECK(bad_text.find("| eil51-m2.bound.s1.t3 |") != std::string::npos);
  CHECK(bad_text.find("MISMATCH") != std::string::npos);
}

TEST_CASE("sweep: a branch-and-cut optimum re-checked by GLPK (check_mtsplib.py --glpk)",
          "[sweep]") {
  const std::string dir = duet::test::temp_dir("sweep-glpk");
  eil51_bound_sweep(dir, 2, 60);
  const std::string path = dir + "/d/records/eil51-m2.bound.s1.t60.json";
  json r = json::parse(read_text(path));
  REQUIRE(r["status"] == "optimal");  // proven by branch and cut (222.73) within 60 s
  REQUIRE(r["counters"]["lower_method"] == "branch_and_cut");
  auto check = [&] { return check_mtsplib(dir, std::string(" --glpk ") + DUET_MTSP_GLPK); };
  const auto [ok, text] = check();
  INFO(text);
  CHECK(ok == 0);
  CHECK(text.find("branch_and_cut: GLPK proven") != std::string::npos);
  // Longer tours (every tour's first two cities swapped), the record still calling them
  // optimal: the tours check and GLPK both object (GLPK finds a plan below their makespan).
  json tours = r["tours"];
  for (auto& tour : tours)
    if (tour.size() >= 2) std::swap(tour[0], tour[1]);
  r["tours"] = tours;
  std::ofstream(path) << r.dump();
  const auto [bad, bad_text] = check();
  CHECK(bad == 1);
  CHECK(bad_text.find("MISMATCH") != std::string::npos);
  CHECK(bad_text.find("NOT RE-CHECKED") != std::string::npos);
}
