// Every subcommand's exit codes, as the README promises: 0 ok, 1 input error, 2 usage error,
// 3 no solution; every error is one line on stderr. (4, an internal error, needs a bug.)
#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <string>

#include "tests/support.hpp"

using duet::test::run_duet;
using duet::test::source_path;

namespace {

void expect(const std::string& args, int code) {
  INFO("duet " << args);
  const auto r = run_duet(args);
  INFO(r.err);
  CHECK(r.exit_code == code);
  if (code != 0) {
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.err.find("duet: ") == 0);
  }
}

}  // namespace

TEST_CASE("every subcommand: 0 ok, 1 input error, 2 usage error, 3 no solution", "[app][fast]") {
  const std::string dir = duet::test::temp_dir("exit");
  const std::string tiny = source_path("tests/data/tiny.json");
  const std::string missing = dir + "/missing.json";
  const std::string cache = " --cache-dir " + dir;
  std::ofstream(dir + "/garbage.json") << "{\"arms\": [";
  const std::string garbage = dir + "/garbage.json";

  // Usage errors common to all: an unknown subcommand or flag, a flag value out of range.
  expect("no-such-command", 2);
  expect("", 2);

  expect("generate random --tasks 5 --seed 2 --out " + dir + "/r.json", 0);
  expect("generate random --tasks 0", 2);
  expect("generate random --restricted 2", 2);
  expect("generate random --bogus", 2);

  expect("info " + tiny + cache, 0);
  expect("info " + missing, 1);
  expect("info " + garbage, 1);
  expect("info " + tiny + " --tolerance -1", 2);
  expect("info " + tiny + " --threads x", 2);

  expect("export " + tiny, 0);
  expect("export " + missing, 1);
  expect("export", 2);

  expect("conflict " + tiny + " --a home,home --b home,home" + cache, 0);
  expect("conflict " + tiny + " --a home,9999 --b home,home", 1);
  expect("conflict " + tiny + " --a home --b home,home", 2);

  const std::string plan = dir + "/p.json";
  const std::string quick = " --generations 3 --plans 3 --quiet" + cache;
  expect("solve " + tiny + " --method exact --out " + plan + quick, 0);
  expect("solve " + tiny + " --method memetic --children 5 --out " + dir + "/m.json" + quick, 0);
  expect("solve " + missing + quick, 1);
  expect("solve " + tiny + " --method simulated-annealing" + quick, 2);
  expect("solve " + tiny + " --population 1" + quick, 2);
  expect("solve " + tiny + " --time-limit 0" + quick, 2);
  expect("solve " + tiny + " --time-limit abc" + quick, 2);
  expect("solve " + tiny + " --mutation-rate 2" + quick, 2);
  expect("solve " + tiny + " --out " + dir + "/no/such/dir/\\0/x.json --method sync-ga" + quick,
         0);  // folders are created

  expect("verify " + tiny + " " + plan + cache, 0);
  expect("verify " + tiny + " " + missing + cache, 1);
  expect("verify " + tiny + " " + garbage + cache, 1);
  expect("verify " + tiny, 2);

  expect("plot " + tiny + " " + plan + " --out " + dir + "/p.svg" + cache, 0);
  expect("plot " + tiny + " " + missing + " --out " + dir + "/p.svg", 1);
  expect("plot " + tiny + " " + plan + " --out " + dir + "/p.svg --kind pie", 2);

  expect("reproduce " + tiny + " --plans 2 --generations 2 --bound-time 1 --memetic-time 1 " +
             "--quiet --out-dir " + dir + "/rep" + cache,
         0);
  expect("reproduce " + missing, 1);
  expect("reproduce " + tiny + " --plans 0", 2);

  const std::string timing = source_path("tests/data/timing/");
  expect("coordinate " + timing + "blocked_wait.json", 0);
  expect("coordinate " + timing + "end_conflict.json", 3);
  expect("coordinate " + timing + "deadlock.json", 3);
  expect("coordinate " + timing + "deadlock.json --method milp", 3);
  expect("coordinate " + timing + "bad_index.json", 1);
  expect("coordinate " + timing + "bad_syntax.json", 1);
  expect("coordinate " + timing + "blocked_wait.json --method magic", 2);

  expect("bound " + tiny + " --time-limit 2", 0);
  expect("bound " + missing, 1);
  expect("bound", 2);
  expect("bound " + tiny + " --time-limit -1", 2);
  expect("bound --tsplib " + missing, 1);
  expect("bound --tsplib " + source_path("instances/tsplib/eil51.tsp") + " --vehicles 1", 2);

  expect("bench-timing --problems x", 2);
  expect("bench-bounds --time-limit x", 2);
  expect("bench-timing --help", 0);
  expect("bench-bounds --help", 0);
}
