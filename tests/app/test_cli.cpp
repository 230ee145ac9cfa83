// End-to-end tests of the duet command line on small instances.
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support.hpp"

using duet::test::run_duet;
using duet::test::source_path;

TEST_CASE("every bad instance file exits non-zero with one line naming the field", "[app][fast]") {
  std::ifstream manifest(source_path("tests/data/bad_instances/expected.txt"));
  std::string line;
  while (std::getline(manifest, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto tab = line.find('\t');
    const std::string file = line.substr(0, tab);
    INFO(file);
    const auto r = run_duet("info --no-cache " + source_path("tests/data/bad_instances/" + file));
    CHECK(r.exit_code == 1);
    CHECK(r.out.empty());
    CHECK(r.err.find(line.substr(tab + 1)) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
}

TEST_CASE("a missing file and bad arguments fail cleanly", "[app][fast]") {
  const auto missing = run_duet("info /nonexistent/instance.json");
  CHECK(missing.exit_code == 1);
  CHECK(missing.err.find("cannot read") != std::string::npos);
  CHECK(run_duet("info").exit_code != 0);
  CHECK(run_duet("no-such-command").exit_code != 0);
  const auto tiny = source_path("tests/data/tiny.json");
  CHECK(run_duet("conflict " + tiny + " --a home --b home,home").exit_code == 2);
  CHECK(run_duet("conflict " + tiny + " --a home,9999 --b home,home").exit_code == 1);
  CHECK(run_duet("info " + tiny + " --tolerance -1").exit_code != 0);
}

TEST_CASE("generate paper102 writes the committed instance", "[app]") {
  const auto r = run_duet("generate paper102 --out -");
  REQUIRE(r.exit_code == 0);
  CHECK(nlohmann::json::parse(r.out) ==
        nlohmann::json::parse(duet::test::read_text(source_path("instances/paper102.json"))));
  const auto a = run_duet("generate random --tasks 30 --seed 4 --restricted 0.5 --out -");
  const auto b = run_duet("generate random --tasks 30 --seed 4 --restricted 0.5 --out -");
  REQUIRE(a.exit_code == 0);
  CHECK(a.out == b.out);
}

TEST_CASE("info --json reports reach, densities and the relation", "[app]") {
  const std::string cache = duet::test::temp_dir("cli-cache");
  const auto r =
      run_duet("info --json --cache-dir " + cache + " " + source_path("instances/paper102.json"));
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["tasks"] == 102);
  CHECK(j["served_by"]["A"] == 72);
  CHECK(j["served_by"]["B"] == 72);
  CHECK(j["served_by"]["both"] == 42);
  CHECK(j["relation"]["cache"] == "miss");
  CHECK(j["conflicts"]["move-move"]["pairs"] == 72u * 73u / 2u * 72u * 73u / 2u);
  const auto again = nlohmann::json::parse(
      run_duet("info --json --cache-dir " + cache + " " + source_path("instances/paper102.json"))
          .out);
  CHECK(again["relation"]["cache"] == "hit");
  CHECK(again["conflicts"] == j["conflicts"]);
  // On demand (forced): sampled densities, marked as estimates.
  const auto lazy =
      nlohmann::json::parse(run_duet("info --json --no-cache --dense-limit 0 --samples 500 " +
                                     source_path("tests/data/tiny.json"))
                                .out);
  CHECK(lazy["relation"]["mode"] == "on-demand");
  CHECK(lazy["conflicts"]["move-move"]["exact"] == false);
}

TEST_CASE("export lists nodes, joint angles and a square travel matrix", "[app]") {
  const auto r = run_duet("export " + source_path("tests/data/tiny.json"));
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  for (const char* arm : {"A", "B"}) {
    const auto& a = j["arms"][arm];
    CHECK(a["nodes"][0] == "home");
    const auto n = a["nodes"].size();
    CHECK(a["joints_rad"].size() == n);
    REQUIRE(a["travel_time_s"].size() == n);
    for (std::size_t u = 0; u < n; ++u) {
      CHECK(a["travel_time_s"][u].size() == n);
      CHECK(a["travel_time_s"][u][u] == 0.0);
    }
  }
  CHECK(j["tasks"].size() == 6);
}

TEST_CASE("conflict answers one look-up", "[app][fast]") {
  const auto p = source_path("instances/paper102.json");
  const auto homes = run_duet("conflict " + p + " --a home,home --b home,home --json");
  REQUIRE(homes.exit_code == 0);
  CHECK(nlohmann::json::parse(homes.out)["conflict"] == false);
  // Both arms standing on the same middle task (id 8, x = 0): a certain conflict.
  const auto same = run_duet("conflict " + p + " --a 8,8 --b 8,8 --json");
  CHECK(nlohmann::json::parse(same.out)["conflict"] == true);
}

TEST_CASE("every command has --help", "[app][fast]") {
  for (const char* cmd : {"generate", "info", "export", "conflict"}) {
    INFO(cmd);
    const auto r = run_duet(std::string(cmd) + " --help");
    CHECK(r.exit_code == 0);
    CHECK(r.out.find("Usage") != std::string::npos);
  }
}

TEST_CASE("open paths (return_home false): memetic without a bound, relaxation refused", "[app]") {
  const std::string dir = duet::test::temp_dir("open");
  auto j = nlohmann::json::parse(duet::test::read_text(source_path("tests/data/tiny.json")));
  j["return_home"] = false;
  std::ofstream(dir + "/open.json") << j.dump();
  const std::string args = dir + "/open.json --cache-dir " + dir + " --quiet --generations 3";
  const auto m = run_duet("solve " + args + " --children 20 --json --out " + dir + "/p.json");
  REQUIRE(m.exit_code == 0);
  CHECK(nlohmann::json::parse(m.out)["lower_bound"].is_null());
  CHECK(run_duet("verify " + dir + "/open.json " + dir + "/p.json --cache-dir " + dir).exit_code ==
        0);
  const auto r = run_duet("solve " + args + " --method relaxation");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("return_home") != std::string::npos);
}

TEST_CASE("info on large cells answers quickly in little memory", "[app]") {
  // Found by a hostile run: `info` on a 500-task cell peaked at 443 MB (each sampled pair made a
  // row of the on-demand memo) and failed under a 500 MB address-space limit; on 3 000 tasks it
  // made every state's sweep up front and had not answered after 30 s.
  const std::string dir = duet::test::temp_dir("large-info");
  for (const int tasks : {500, 3000}) {
    const std::string cell = dir + "/r" + std::to_string(tasks) + ".json";
    REQUIRE(run_duet("generate random --tasks " + std::to_string(tasks) + " --seed 1 --out " + cell)
                .exit_code == 0);
    INFO(tasks << " tasks");
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = run_duet("info --json --no-cache " + cell);
    const int limited = std::system(("sh -c 'ulimit -v 400000; exec " + std::string(DUET_BINARY) +
                                     " info --no-cache " + cell + "' >/dev/null 2>&1")
                                        .c_str());
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    CHECK(WIFEXITED(limited));
    CHECK(WEXITSTATUS(limited) == 0);
    CHECK(r.exit_code == 0);
    CHECK(r.err.empty());
    CHECK(seconds < 30.0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["relation"]["mode"] == "on-demand");
  }
}
