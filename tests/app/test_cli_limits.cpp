// Time limits and signals on the command line (issue 11): every --time-limit honoured within
// 5 % + 0.5 s, measured from outside the process, on inputs large enough to need it; SIGTERM
// and SIGINT alike make solve and bound write what they have and exit 5.
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support.hpp"

using duet::test::read_text;
using duet::test::run_duet;
using duet::test::source_path;

namespace {

// A random EUC_2D TSPLIB file of `nodes` nodes (deterministic).
std::string random_tsplib(const std::string& dir, int nodes) {
  const std::string path = dir + "/rand" + std::to_string(nodes) + ".tsp";
  std::ofstream out(path);
  out << "NAME : rand" << nodes << "\nTYPE : TSP\nDIMENSION : " << nodes
      << "\nEDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n";
  std::uint64_t x = 88172645463325252ULL;  // xorshift64
  auto next = [&x] {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    return static_cast<int>(x % 1000);
  };
  for (int i = 1; i <= nodes; ++i) out << i << " " << next() << " " << next() << "\n";
  out << "EOF\n";
  return path;
}

struct Timed {
  duet::test::RunResult run;
  double seconds = 0.0;
};

// `wrapper` (a `timeout ...` prefix) duet ARGS, timed from outside the process.
Timed run_wrapped(const std::string& wrapper, const std::string& args, const std::string& tag) {
  const auto t0 = std::chrono::steady_clock::now();
  Timed t;
  const std::string dir = duet::test::temp_dir(tag);
  const std::string cmd = wrapper + " " + std::string(DUET_BINARY) + " " + args + " >" + dir +
                          "/out.txt 2>" + dir + "/err.txt";
  const int status = std::system(cmd.c_str());
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t.run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  t.run.out = read_text(dir + "/out.txt");
  t.run.err = read_text(dir + "/err.txt");
  return t;
}

// duet ARGS with a hard stop (SIGKILL after `kill_after` s), so that a build that ignores the
// limit fails the test instead of hanging the suite.
Timed run_limited(const std::string& args, int kill_after) {
  return run_wrapped("timeout -s KILL " + std::to_string(kill_after), args, "limited");
}

// `signal` (INT or TERM) to duet ARGS after `after` seconds; SIGKILL 20 s later if it ignores it.
Timed run_signalled(const std::string& signal, double after, const std::string& args) {
  return run_wrapped("timeout --preserve-status -k 20 -s " + signal + " " + std::to_string(after),
                     args, "signalled");
}

double allowed(double limit) {
  return 1.05 * limit + 0.5;
}

// paper102's relation computed on demand: nothing to build up front (a dense build is not
// interruptible and counts in a solve's limit), so the limit alone decides the run time.
const std::string kOnDemand = " --no-cache --dense-limit 0";

}  // namespace

// Tagged by the library each test exercises, so that CTest runs them beside [app].
TEST_CASE("solve: --time-limit is honoured by every method, the GA's first plan included",
          "[pipeline]") {
  // From the finding "a 3 000-task cell with --time-limit 1 still building the GA's initial
  // population after 120 s": the construction of an individual (alignment, then its local
  // search) never looked at the limit. 10^8 local-search moves per individual make that
  // construction take minutes on paper102 too, so the limit alone can end it.
  const std::string inst = source_path("instances/paper102.json");
  const std::string cache = kOnDemand;
  const double limit = 1.0;
  for (const char* method : {"sync-ga", "paper", "exact", "memetic", "relaxation"}) {
    INFO(method);
    const std::string dir = duet::test::temp_dir("limit-method");
    const Timed t =
        run_limited("solve " + inst + " --method " + method +
                        " --time-limit 1 --ls-moves 100000000 --memetic-ls-moves 100000000"
                        " --relaxation-iterations 1000000000 --quiet --json --out " +
                        dir + "/p.json" + cache,
                    30);
    INFO(t.run.err);
    CHECK(t.seconds <= allowed(limit));
    REQUIRE(t.run.exit_code == 0);
    const auto j = nlohmann::json::parse(t.run.out);
    CHECK(j["status"] == "time_limit");
    CHECK(run_duet("verify " + inst + " " + dir + "/p.json" + cache).exit_code == 0);
  }
}

TEST_CASE("solve --json without a plan: exit 3 and a summary with the status", "[app]") {
  const Timed t =
      run_limited("solve " + source_path("instances/paper102.json") +
                      " --method relaxation --relaxation-runs 0 --quiet --json" + kOnDemand,
                  30);
  CHECK(t.run.exit_code == 3);
  const auto j = nlohmann::json::parse(t.run.out);
  // No tours to time: no plan, and no proof that none exists.
  CHECK(j["status"] == "not_found");
  CHECK(j["makespan"].is_null());
  CHECK(j["error"] == "no relaxation tours within the limits");
  CHECK(t.run.err.find("duet: no relaxation tours within the limits") != std::string::npos);
}

TEST_CASE("bound --tsplib: --time-limit is honoured on 500 and 2 000 nodes", "[bounds]") {
  // The finding: 500 or 2 000 nodes with --time-limit 1 had not answered after 30 s. At 2 000
  // nodes reading the file into its matrices alone takes 0.4 s (0.8 s on a loaded machine),
  // not interruptible: 2 s there.
  const std::string dir = duet::test::temp_dir("bound-limit");
  for (const int nodes : {500, 2000}) {
    INFO(nodes << " nodes");
    const double limit = nodes == 500 ? 1.0 : 2.0;
    const std::string file = random_tsplib(dir, nodes);
    const Timed t =
        run_limited("bound --json --time-limit " + std::to_string(limit) + " --tsplib " + file, 30);
    INFO(t.run.err);
    CHECK(t.seconds <= allowed(limit));
    REQUIRE(t.run.exit_code == 0);
    const auto j = nlohmann::json::parse(t.run.out);
    CHECK(j["status"] == "time_limit");
    CHECK(j["lower_bound"].get<double>() > 0.0);
    CHECK(j["lower_bound"].get<double>() <= j["upper_bound"].get<double>());
  }
}

TEST_CASE("bound --tsplib: the LP rounds and branch and cut stop at the limit (76 nodes, m=5)",
          "[bounds]") {
  // The finding: eil76 with m=5 and --time-limit 30 took 38.3 s (the LP's separation rounds
  // and CBC's root ran past it). 76 random nodes, 5 vehicles: the same shape in 2 s.
  const std::string dir = duet::test::temp_dir("bound-lp");
  const std::string file = random_tsplib(dir, 76);
  const Timed t = run_limited("bound --json --vehicles 5 --time-limit 2 --tsplib " + file, 60);
  INFO(t.run.err);
  CHECK(t.seconds <= allowed(2.0));
  REQUIRE(t.run.exit_code == 0);
  const auto j = nlohmann::json::parse(t.run.out);
  CHECK(j["status"] == "time_limit");
  CHECK(j["lower_bound"].get<double>() <= j["upper_bound"].get<double>());
}

TEST_CASE("bound: SIGTERM and SIGINT write the report (status interrupted) and exit 5",
          "[bounds]") {
  const std::string dir = duet::test::temp_dir("bound-signal");
  const std::string file = random_tsplib(dir, 500);
  for (const std::string signal : {"TERM", "INT"}) {
    INFO("SIG" << signal);
    const std::string out = dir + "/report-" + signal + ".json";
    const Timed t =
        run_signalled(signal, 1.0, "bound --time-limit 600 --tsplib " + file + " --out " + out);
    INFO(t.run.err);
    CHECK(t.seconds < 1.0 + 0.5);
    CHECK(t.run.exit_code == 5);
    REQUIRE(std::filesystem::exists(out));
    const auto j = nlohmann::json::parse(read_text(out));
    CHECK(j["status"] == "interrupted");
    CHECK(j["lower_bound"].get<double>() <= j["upper_bound"].get<double>());
    CHECK(j["tsplib_node_tours"].size() == 2);
    // Nothing half-written beside it.
    for (const auto& entry : std::filesystem::directory_iterator(dir))
      CHECK(entry.path().extension() != ".tmp");
  }
}

TEST_CASE("solve honours --time-limit on a 3 000-task cell", "[app][limits]") {
  // Found by a hostile run: with --time-limit 1 the solve was still building the GA's first
  // plans after 120 s (every on-demand sweep was made up front, then the bound and the
  // relaxation's matrices ran past a spent limit).
  const std::string dir = duet::test::temp_dir("limit-3000");
  const std::string cell = dir + "/r3000.json";
  REQUIRE(run_duet("generate random --tasks 3000 --seed 1 --out " + cell).exit_code == 0);
  const double limit = 3.0;
  const Timed t = run_limited(
      "solve " + cell + " --time-limit 3 --quiet --no-cache --json --out " + dir + "/plan.json",
      60);
  INFO(t.run.err);
  CHECK(t.seconds <= 1.05 * limit + 0.5 + 0.3);  // + 0.3 s to start the process
  if (t.run.exit_code == 0) {
    CHECK(nlohmann::json::parse(t.run.out)["status"] == "time_limit");
    CHECK(run_duet("verify --no-cache " + cell + " " + dir + "/plan.json").exit_code == 0);
  } else {
    CHECK(t.run.exit_code == 3);  // no plan in the time: said so, on time
  }
}
