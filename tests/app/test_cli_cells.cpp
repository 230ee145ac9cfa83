// End-to-end: the command line on cells of three and four arms (issue "Three or more arms").
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support.hpp"

using duet::test::read_text;
using duet::test::run_duet;
using duet::test::source_path;

namespace {

struct Line3 {
  std::string dir = duet::test::temp_dir("cells");
  std::string inst = dir + "/line3.json";
  std::string cache = " --cache-dir " + dir + "/cache";
  Line3() {
    REQUIRE(run_duet("generate line --arms 3 --tasks 40 --seed 7 --out " + inst).exit_code == 0);
  }
};

}  // namespace

TEST_CASE("cli: generate, info, export and conflict on a three-arm line", "[app][cells]") {
  const Line3 c;
  const auto info = run_duet("info --json " + c.inst + c.cache);
  REQUIRE(info.exit_code == 0);
  const auto j = nlohmann::json::parse(info.out);
  CHECK(j["arms"] == 3);
  REQUIRE(j["pairs"].size() == 3);
  CHECK(j["pairs"][0]["arms"] == nlohmann::json{"A", "B"});
  CHECK(j["pairs"][1]["arms"] == nlohmann::json{"A", "C"});
  CHECK(j["pairs"][1]["can_meet"] == false);
  CHECK(j["pairs"][1]["relation"]["mode"] == "disjoint");
  CHECK(j["pairs"][0]["can_meet"] == true);
  CHECK(j["pairs"][2]["relation"]["mode"] == "dense");
  CHECK(j["served_by"]["shared"].get<int>() > 0);
  // The text output names each pair.
  const auto text = run_duet("info " + c.inst + c.cache);
  CHECK(text.out.find("conflict relation A-C: the arms cannot meet") != std::string::npos);
  CHECK(text.out.find("conflict relation B-C: dense") != std::string::npos);

  const auto exported = nlohmann::json::parse(run_duet("export " + c.inst).out);
  CHECK(exported["arms"].size() == 3);
  CHECK(exported["arms"].contains("C"));

  // conflict --arms: any two arms, either order; A and C never conflict.
  CHECK(run_duet("conflict " + c.inst + " --arms A,C --a home,home --b home,home").out ==
        "A at home,home vs C at home,home: no conflict (the arms cannot meet)\n");
  const auto bc = run_duet("conflict --json " + c.inst + " --arms B,C --a home,home --b home,home");
  CHECK(bc.exit_code == 0);
  CHECK(nlohmann::json::parse(bc.out)["conflict"] == false);
  const auto bad = run_duet("conflict " + c.inst + " --arms A,D --a home,home --b home,home");
  CHECK(bad.exit_code == 2);
  CHECK(bad.err == "duet: usage: --arms: no arm named 'D' (the cell has A, B, C)\n");
  CHECK(run_duet("conflict " + c.inst + " --arms B,B --a home,home --b home,home").exit_code == 2);
}

TEST_CASE("cli: solve, verify and plot a three-arm cell; two-arm methods refuse", "[app][cells]") {
  const Line3 c;
  const std::string plan = c.dir + "/plan.json", again = c.dir + "/again.json";
  const std::string args = " --seed 3 --children 30 --bound-time 2 --quiet" + c.cache;
  const auto r = run_duet("solve --json " + c.inst + args + " --out " + plan);
  REQUIRE(r.exit_code == 0);
  const auto s = nlohmann::json::parse(r.out);
  CHECK(s["method"] == "memetic");
  CHECK(s["status"] == "iteration_limit");
  REQUIRE(s["lower_bound"].is_number());
  CHECK(s["makespan"].get<double>() >= s["lower_bound"].get<double>());
  // Same seed and children, same plan file.
  REQUIRE(run_duet("solve " + c.inst + args + " --out " + again).exit_code == 0);
  CHECK(read_text(plan) == read_text(again));
  const auto file = nlohmann::json::parse(read_text(plan));
  CHECK(file["sequences"].size() == 3);
  std::size_t tasks = 0;
  for (const char* arm : {"A", "B", "C"}) tasks += file["sequences"][arm].size();
  CHECK(tasks == 40);
  const auto v = run_duet("verify --json " + c.inst + " " + plan + c.cache);
  CHECK(v.exit_code == 0);
  CHECK(nlohmann::json::parse(v.out)["valid"] == true);

  const auto relax = run_duet("solve --json --method relaxation " + c.inst + args);
  REQUIRE(relax.exit_code == 0);
  CHECK(nlohmann::json::parse(relax.out)["makespan"].get<double>() >=
        s["lower_bound"].get<double>());

  for (const char* method : {"sync-ga", "paper", "exact"}) {
    const auto refused = run_duet("solve --quiet " + c.inst + " --method " + method + c.cache);
    CHECK(refused.exit_code == 2);
    CHECK(refused.err.starts_with(std::string("duet: usage: --method: ") + method +
                                  " is one of the seed's two-arm methods ("));
    CHECK(refused.err.ends_with("); this cell has 3 arms (use memetic or relaxation)\n"));
    CHECK(std::count(refused.err.begin(), refused.err.end(), '\n') == 1);  // one line
  }

  const auto reproduce = run_duet("reproduce --quiet " + c.inst + c.cache);
  CHECK(reproduce.exit_code == 2);
  CHECK(reproduce.err ==
        "duet: usage: reproduce: the seed's pipeline plans two arms; this cell has 3\n");
  // Layout design places all three arms; the written cell's plan verifies there.
  const std::string moved = c.dir + "/moved.json", moved_plan = c.dir + "/moved-plan.json";
  const auto layout = run_duet("layout --json --quiet " + c.inst + " --out " + moved + " --plan " +
                               moved_plan + " --evaluations 40 --rounds 1 --solve-time 2");
  REQUIRE(layout.exit_code == 0);
  const auto lj = nlohmann::json::parse(layout.out);
  CHECK(nlohmann::json::parse(read_text(moved))["arms"].size() == 3);
  const auto moved_check = run_duet("verify --json " + moved + " " + moved_plan);
  CHECK(moved_check.exit_code == 0);
  CHECK(nlohmann::json::parse(moved_check.out)["valid"] == true);
  CHECK(lj.dump().find("C.mount_deg") != std::string::npos);

  // Figures: three Gantt lanes, the coordination diagram of a chosen pair.
  const std::string svg = c.dir + "/f.svg";
  REQUIRE(run_duet("plot " + c.inst + " " + plan + " --kind gantt --out " + svg).exit_code == 0);
  CHECK(read_text(svg).find("data-arm=\"C\"") != std::string::npos);
  REQUIRE(run_duet("plot " + c.inst + " " + plan + " --kind coordination --arms C,B --out " + svg +
                   c.cache)
              .exit_code == 0);
  CHECK(read_text(svg).find("B&apos;s elapsed busy time") != std::string::npos);
  CHECK(read_text(svg).find("C&apos;s points") != std::string::npos);
  REQUIRE(run_duet("plot " + c.inst + " " + plan + " --kind cell --out " + svg).exit_code == 0);
  CHECK(read_text(svg).find("reach C") != std::string::npos);
}

TEST_CASE("cli: coordinate times three chains; the committed K-arm instances load",
          "[app][cells]") {
  const std::string dir = duet::test::temp_dir("chains");
  const std::string p = dir + "/k3.json";
  {
    std::ofstream out(p);
    out << R"({"chains": [[1, 1], [1, 1], [1, 1]],
               "conflicts": [{"chains": [0, 1], "op_op": [[1, 1]]},
                             {"chains": [1, 2], "op_op": [[1, 1]]},
                             {"chains": [0, 2], "op_op": [[2, 2]]}]})";
  }
  for (const char* method : {"exact", "milp", "priority"}) {
    const auto r = run_duet("coordinate --json --method " + std::string(method) + " " + p);
    REQUIRE(r.exit_code == 0);
    CHECK(nlohmann::json::parse(r.out)["makespan"] == 3.0);  // chain 1 waits for both others
  }
  for (const char* name : {"instances/line3-150-s1.json", "instances/table4-200-s1.json"}) {
    const auto r = run_duet("export " + source_path(name));
    REQUIRE(r.exit_code == 0);
    const bool table = std::string(name).find("table") != std::string::npos;
    CHECK(nlohmann::json::parse(r.out)["arms"].size() == (table ? 4u : 3u));
  }
}

TEST_CASE("cli: a sweep over a three-arm cell records verified plans (solves and a layout)",
          "[app][cells]") {
  const Line3 c;
  const nlohmann::json spec = {
      {"name", "cells"},
      {"instances", {{{"file", c.inst}}}},
      {"methods",
       {{{"name", "memetic"}, {"solve", {{"method", "memetic"}, {"children", 20}}}},
        {{"name", "relaxation"}, {"solve", {{"method", "relaxation"}}}},
        // Layout on three arms: the written cell's plan verified against its three pairs.
        {{"name", "layout"},
         {"layout",
          {{"evaluations", 30}, {"rounds", 1}, {"local_starts", 1}, {"solve_time", 2}}}}}},
      {"seeds", 1u},
      {"time_limits", {30}}};
  std::ofstream(c.dir + "/spec.json") << spec.dump();
  REQUIRE(run_duet("sweep plan " + c.dir + "/spec.json --out " + c.dir + "/d").exit_code == 0);
  const auto run = run_duet("sweep local " + c.dir + "/d --sequential");
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const auto report = run_duet("sweep report " + c.dir + "/d --markdown");
  INFO(report.err);
  REQUIRE(report.exit_code == 0);  // every record's plan verified again against all three pairs
  int records = 0;
  for (const auto& e : std::filesystem::directory_iterator(c.dir + "/d/records")) {
    const auto r = nlohmann::json::parse(read_text(e.path().string()));
    CHECK(r["verified"] == true);
    CHECK(r["makespan"].is_number());
    ++records;
  }
  CHECK(records == 3);
  CHECK(report.out.find("| layout |") != std::string::npos);
}
