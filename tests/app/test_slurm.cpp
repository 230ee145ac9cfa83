// A real Slurm: scripts/slurm_local.sh brings up munged, slurmctld and slurmd on this machine (one
// node), `duet sweep slurm --submit --wait` runs the small sweep as an array job, and its records
// and report equal those of the same sweep run sequentially. Needs root and Debian's slurm-wlm and
// munge (scripts/setup.sh installs them); the cluster is stopped after, whatever the outcome.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/app/sweep_support.hpp"
#include "tests/support.hpp"

using duet::test::run_duet;
using duet::test::source_path;

namespace {
struct LocalSlurm {
  std::string state;
  explicit LocalSlurm(std::string s) : state(std::move(s)) {}
  int start() const {
    return std::system(("bash " + source_path("scripts/slurm_local.sh") + " start " + state + " >" +
                        state + "-start.log 2>&1")
                           .c_str());
  }
  ~LocalSlurm() {
    std::system(
        ("bash " + source_path("scripts/slurm_local.sh") + " stop " + state + " >/dev/null 2>&1")
            .c_str());
  }
};
}  // namespace

TEST_CASE("sweep slurm: an sbatch array on a one-node Slurm equals the sequential sweep",
          "[slurm]") {
  REQUIRE(::geteuid() == 0);  // slurmd and munged: run the suite as root (README, CI)
  const std::string dir = duet::test::temp_dir("sweep-slurm");
  const std::string spec = duet::test::write_sweep_spec(dir);
  const LocalSlurm cluster(dir + "/slurm");
  const int up = cluster.start();
  INFO(duet::test::read_text(dir + "/slurm-start.log"));
  REQUIRE(up == 0);
  ::setenv("SLURM_CONF", (dir + "/slurm/slurm.conf").c_str(), 1);
  for (const char* d : {"seq", "slurm"})
    REQUIRE(run_duet("sweep plan " + spec + " --out " + dir + "/" + d).exit_code == 0);
  REQUIRE(run_duet("sweep local " + dir + "/seq --sequential").exit_code == 0);
  const auto r = run_duet("sweep slurm " + dir + "/slurm --submit --wait --throttle 2 --margin 30");
  INFO(r.out + r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.find("12 jobs: 12 done") != std::string::npos);
  CHECK(duet::test::deterministic_records(dir + "/seq") ==
        duet::test::deterministic_records(dir + "/slurm"));
  // Each array task left its log.
  int logs = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir + "/slurm/logs"))
    logs += e.path().filename().string().rfind("slurm-", 0) == 0;
  CHECK(logs == 12);
  for (const char* d : {"seq", "slurm"})
    REQUIRE(run_duet(std::string("sweep report ") + dir + "/" + d + " --csv").exit_code == 0);
  CHECK(duet::test::summary_without_times(dir + "/seq") ==
        duet::test::summary_without_times(dir + "/slurm"));
  // Submitted again, nothing is left to run.
  const auto again = run_duet("sweep slurm " + dir + "/slurm");
  CHECK(again.err.find("(0 of 12 jobs to run") != std::string::npos);

  // The scheduler's stop (SIGTERM, as at a task's time limit; here scancel) reaches the run: it
  // writes its record with its best plan, marked interrupted.
  const nlohmann::json long_spec = {
      {"name", "stop"},
      {"instances", {{{"generate", "random --tasks 40 --seed 3"}}}},
      {"methods", {{{"name", "memetic"}, {"solve", {{"method", "memetic"}}}}}},
      {"time_limits", {40}}};
  std::ofstream(dir + "/stop.json") << long_spec.dump();
  REQUIRE(run_duet("sweep plan " + dir + "/stop.json --out " + dir + "/stop").exit_code == 0);
  const auto submitted = run_duet("sweep slurm " + dir + "/stop --submit");
  INFO(submitted.out + submitted.err);
  REQUIRE(submitted.exit_code == 0);
  const std::size_t at = submitted.out.find("Submitted batch job ");
  REQUIRE(at != std::string::npos);
  const std::string job = std::to_string(std::stol(submitted.out.substr(at + 20)));
  const std::string record = dir + "/stop/records/random40-s3.memetic.s1.t40.json";
  auto state = [&] {
    FILE* p = ::popen(("squeue -h -o %T -j " + job + " 2>/dev/null").c_str(), "r");
    char buf[64] = {};
    const std::size_t n = p ? std::fread(buf, 1, sizeof buf - 1, p) : 0;
    if (p) ::pclose(p);
    return std::string(buf, n);
  };
  for (int k = 0; k < 150 && state().find("RUNNING") == std::string::npos; ++k) ::usleep(100000);
  ::sleep(3);  // the run is in its search
  CHECK(std::system(("scancel --batch --signal=TERM " + job).c_str()) == 0);
  for (int k = 0; k < 200 && !std::filesystem::exists(record); ++k) ::usleep(100000);
  REQUIRE(std::filesystem::exists(record));
  const nlohmann::json stopped = nlohmann::json::parse(duet::test::read_text(record));
  CHECK(stopped["status"] == "interrupted");
  CHECK(stopped["verified"] == true);
  CHECK(stopped["wall_seconds"].get<double>() < 30.0);
  ::unsetenv("SLURM_CONF");
}
