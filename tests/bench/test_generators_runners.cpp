// The generators' one table read by both grammars (duet generate, sweep specs), and the Slurm
// runner's small formats.
#include <catch2/catch.hpp>

#include "bench/generator_calls.hpp"
#include "bench/runners.hpp"
#include "core/errors.hpp"

using namespace duet;

TEST_CASE("a sweep's generator call makes what the generator's table row makes", "[sweep][fast]") {
  for (const Generator& g : generators()) {
    GeneratorArgs args;
    args.arms = g.default_arms;
    args.tasks = 12;
    args.seed = 5;
    std::string call(g.name);
    if (g.random) call += " --tasks 12 --seed 5";
    if (!g.restricted_help.empty()) {
      args.restricted = 0.25;
      call += " --restricted 0.25";
    }
    args.cross = g.default_cross;
    if (!g.cross_help.empty()) {
      args.cross = 0.5;
      call += " --cross 0.5";
    }
    if (g.band) {
      args.band = 400.0;
      call += " --band 400";
    }
    INFO(call);
    const Instance made = bench::generate_call(call, "instances[0].generate");
    CHECK(made.fingerprint() == g.make(args).fingerprint());
    if (g.default_arms > 0) CHECK(made.num_arms() == g.default_arms);
  }
  // The K-arm generators take --arms (a sweep's grammar used to know only paper102 and random).
  CHECK(bench::generate_call("line --arms 5 --tasks 20", "f").num_arms() == 5);
}

TEST_CASE("a bad generator call is an error naming the spec field", "[sweep][fast]") {
  for (const char* call :
       {"circle --tasks 3", "random --tasks 0", "random --arms 3", "line --arms 40 --tasks 10",
        "table --arms 3", "paper102 --seed 1", "random --restricted 2", "random --cross 0.5",
        "cross --restricted 0.5", "cross --cross 1.5", "cross --band 0",
        "line --restricted 0.6 --cross 0.6"}) {
    INFO(call);
    try {
      bench::generate_call(call, "instances[2].generate");
      FAIL("accepted");
    } catch (const InputError& e) {
      CHECK(e.field() == "instances[2].generate");
      CHECK(std::string(e.what()).find(call) != std::string::npos);
    }
  }
}

TEST_CASE("the Slurm runner's array ranges and time limits", "[sweep][fast]") {
  CHECK(bench::index_ranges({1, 2, 3, 5, 7, 8, 9}) == "1-3,5,7-9");
  CHECK(bench::index_ranges({4}) == "4");
  CHECK(bench::index_ranges({}).empty());
  CHECK(bench::slurm_time(1.0) == "0-00:01:00");
  CHECK(bench::slurm_time(60.0) == "0-00:01:00");
  CHECK(bench::slurm_time(61.0) == "0-00:02:00");
  CHECK(bench::slurm_time(86400.0 + 3600.0) == "1-01:00:00");
}
