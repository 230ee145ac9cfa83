// End to end on the crossing cells: `duet generate cross`, `duet solve --method optimal` (the
// exact solver of small cells) and `duet bound --collisions` (the bound that counts collisions).
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "tests/support.hpp"

using duet::test::read_text;
using duet::test::run_duet;
using duet::test::source_path;

TEST_CASE("cross cells: the committed ones are what the generator draws", "[app]") {
  const std::string dir = duet::test::temp_dir("cross");
  for (const auto& [args, file] : std::vector<std::pair<std::string, std::string>>{
           {"cross --tasks 60 --seed 1", "instances/cross60-s1.json"},
           {"cross --tasks 8 --seed 1", "instances/tiny/cross8-s1.json"},
           {"random --tasks 10 --seed 1", "instances/tiny/random10-s1.json"},
           {"line --arms 3 --tasks 150 --seed 1 --cross 1", "instances/line3-150-s1-x1.00.json"}}) {
    INFO(args);
    REQUIRE(run_duet("generate " + args + " --out " + dir + "/g.json").exit_code == 0);
    CHECK(read_text(dir + "/g.json") == read_text(source_path(file)));
  }
  const auto bad = run_duet("generate cross --tasks 10 --cross 2");
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("--cross") != std::string::npos);
}

TEST_CASE("solve --method optimal proves a tiny crossing cell's optimum", "[app]") {
  const std::string dir = duet::test::temp_dir("optimal");
  const std::string inst = source_path("instances/tiny/cross8-s1.json");
  const std::string cache = " --cache-dir " + dir + "/cache";
  const auto r = run_duet("solve " + inst + " --method optimal --time-limit 20 --quiet --json" +
                          cache + " --out " + dir + "/p.json");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "optimal");
  CHECK(j["lower_bound_method"] == "plan_search");
  CHECK(j["lower_bound"].get<double>() <= j["makespan"].get<double>());
  CHECK(j["gap"].get<double>() < 1e-8);
  const auto v = run_duet("verify --json " + inst + " " + dir + "/p.json" + cache);
  CHECK(v.exit_code == 0);
  CHECK(nlohmann::json::parse(v.out)["valid"] == true);
  // The plan file says which method and how the search went.
  const auto plan = nlohmann::json::parse(read_text(dir + "/p.json"));
  CHECK(plan["method"] == "optimal");
  CHECK(plan["plan_search"]["leaves"].get<long>() >= 1);
  // Its optimum is above what the collision-free relaxation proves: collisions decide here.
  const auto b = run_duet("bound " + inst + " --time-limit 10 --collisions --json");
  REQUIRE(b.exit_code == 0);
  const auto jb = nlohmann::json::parse(b.out);
  const double optimum = j["makespan"].get<double>();
  CHECK(jb["lower_bound"].get<double>() < 0.9 * optimum);
  // The bound that counts collisions: above the relaxation's, never above the optimum.
  const double counted = jb["collision"]["lower_bound"].get<double>();
  CHECK(counted > jb["lower_bound"].get<double>());
  CHECK(counted <= optimum + 1e-9);
  CHECK(jb["plan_lower_bound"].get<double>() == Approx(counted));
  CHECK(jb["plan_lower_method"] == jb["collision"]["method"]);
  CHECK(jb["lower_bounds"].contains("conflict_clique_lp"));
  // Each bound with the time its method ended, in the order computed.
  for (const auto& [method, value] : jb["lower_bounds"].items()) {
    INFO(method);
    REQUIRE(jb["lower_bound_seconds"].contains(method));
    CHECK(jb["lower_bound_seconds"][method].get<double>() >= 0.0);
    CHECK(jb["lower_bound_seconds"][method].get<double>() <= 10.0 + 1.0);
  }
  CHECK(jb["lower_bound_seconds"]["conflict_clique_lp"].get<double>() >=
        jb["lower_bound_seconds"]["round_trip"].get<double>());
  CHECK(jb["collision"]["clique_cuts"].get<int>() > 0);
  // A time limit ends the search with its status, a plan and a bound below it.
  const auto cut = run_duet("solve " + source_path("instances/cross60-s1.json") +
                            " --method optimal --time-limit 4 --quiet --json" + cache);
  REQUIRE(cut.exit_code == 0);
  const auto jc = nlohmann::json::parse(cut.out);
  CHECK(jc["status"] == "time_limit");
  CHECK(jc["lower_bound"].get<double>() <= jc["makespan"].get<double>());
  CHECK(jc["seconds"].get<double>() < 6.0);
}

TEST_CASE("bound --collisions: the lead term closes random6-s1", "[app]") {
  // Collisions decide this cell's optimum (3.990 s against 3.594 s without them), and no single
  // biclique shows it; the lead-in and lead-out of papers/bounds.md do.
  const std::string inst = source_path("instances/tiny/random6-s1.json");
  const std::string cache = " --cache-dir " + duet::test::temp_dir("lead") + "/cache";
  const auto o =
      run_duet("solve " + inst + " --method optimal --time-limit 20 --quiet --json" + cache);
  REQUIRE(o.exit_code == 0);
  const auto jo = nlohmann::json::parse(o.out);
  REQUIRE(jo["status"] == "optimal");
  const double optimum = jo["makespan"].get<double>();
  const auto b = run_duet("bound " + inst + " --time-limit 10 --collisions --json");
  REQUIRE(b.exit_code == 0);
  const auto jb = nlohmann::json::parse(b.out);
  CHECK(jb["lower_bound"].get<double>() < 0.95 * optimum);
  CHECK(jb["plan_lower_bound"].get<double>() >= 0.99 * optimum);
  CHECK(jb["plan_lower_bound"].get<double>() <= optimum * (1 + 1e-9));
}

TEST_CASE("solve --method optimal with a node limit gives the same result twice", "[app]") {
  // The limits that count (children, nodes) rather than the clock's: a machine's speed then does
  // not decide where the search stops.
  const std::string cmd = "solve " + source_path("instances/tiny/cross10-s1.json") +
                          " --method optimal --start-children 300 --node-limit 40 --time-limit 60 "
                          "--quiet --json --cache-dir " +
                          duet::test::temp_dir("optimal-nodes") + "/cache";
  const auto a = run_duet(cmd), b = run_duet(cmd);
  REQUIRE(a.exit_code == 0);
  REQUIRE(b.exit_code == 0);
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  CHECK(ja["status"] == "iteration_limit");
  CHECK(ja["makespan"] == jb["makespan"]);
  CHECK(ja["lower_bound"] == jb["lower_bound"]);
  CHECK(ja["lower_bound"].get<double>() <= ja["makespan"].get<double>());
}

TEST_CASE("bound --collisions needs a cell", "[app][fast]") {
  const auto r = run_duet("bound --tsplib " + source_path("instances/tsplib/eil51.tsp") +
                          " --collisions --time-limit 1");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--collisions") != std::string::npos);
}
