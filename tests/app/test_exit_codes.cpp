// Every subcommand's exit codes, as the README promises: 0 ok, 1 input error, 2 usage error,
// 3 no solution; every error is one line on stderr. (4, an internal error, needs a bug.)
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/printable.hpp"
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

namespace {

// Issue 11's hostile inputs: exit 1, one line "duet: error: ..." with no raw control byte or
// invalid UTF-8, shorter than 1 KB, containing `needle`, and fast.
void input_error(const std::string& args, const std::string& needle, double max_seconds = 2.0) {
  INFO("duet " << args.substr(0, 300));
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = run_duet(args);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  INFO(r.err.substr(0, 600));
  CHECK(r.exit_code == 1);
  CHECK(seconds < max_seconds);
  CHECK(r.err.rfind("duet: error: ", 0) == 0);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(r.err.size() < 1024);
  const std::string line = r.err.substr(0, r.err.find('\n'));
  CHECK(duet::escape_bytes(line) == line);
  CHECK(r.err.find("json.exception") == std::string::npos);
  CHECK(r.err.find(needle) != std::string::npos);
}

std::string write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// `text` with the first `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("hostile instances: one short line, exit 1, fast", "[app]") {
  const std::string dir = duet::test::temp_dir("hostile-instance");
  const std::string tiny = duet::test::read_text(source_path("tests/data/tiny.json"));
  auto file = [&](const std::string& name, const std::string& text) {
    return write(dir + "/" + name, text);
  };
  const std::string open = "{";
  input_error("export " + file("deep.json", replaced(tiny, open,
                                                     "{\"deep\": " + std::string(10000, '[') +
                                                         std::string(10000, ']') + ",")),
              "deep.json: instance: deep[0][0]");
  input_error("export " + file("deeper.json", "{\"deep\": " + std::string(1000000, '[')),
              "nested deeper than 64 levels");
  input_error("export " + file("dup.json", replaced(tiny, "\"id\": 3", "\"id\": 3, \"id\": 9")),
              "tasks[3]: duplicate key \"id\"");
  for (const std::string id : {"4294967296", "2147483648"})
    input_error("export " + file("id.json", replaced(tiny, "\"id\": 0", "\"id\": " + id)),
                "tasks[0].id: must be a 32-bit integer");
  input_error("bound " + file("speed.json", replaced(tiny, "\"max_speed_deg_s\": [\n        180.0",
                                                     "\"max_speed_deg_s\": [\n        5e-324")),
              "arms.A.max_speed_deg_s[0]: must be in [0.001, 1e6] deg/s (got 5e-324)");
  input_error(
      "solve --method exact --quiet " +
          file("work.json", replaced(tiny, "\"x\": 71.3", "\"x\": 71.3, \"work\": 1.7e308")),
      "tasks[1].work: must be in [0, 1e7] s (got 1.7e+308)");
  input_error(
      "solve --method exact --quiet " +
          file("work2.json", replaced(tiny, "\"x\": 71.3", "\"x\": 71.3, \"work\": 1.8e308")),
      "tasks[1].work: number 1.8e308 is out of range");
  input_error("info " + file("newline.json", replaced(tiny, open, "{\"bad\\nkey\": 1,")),
              "bad\\x0akey: unknown field");
  input_error("info " + file("huge-key.json",
                             replaced(tiny, open, "{\"" + std::string(1 << 20, 'k') + "\": 1,")),
              "... (1048576 bytes): unknown field");
}

TEST_CASE("hostile plan files: one short line, exit 1, fast", "[app]") {
  const std::string dir = duet::test::temp_dir("hostile-plan");
  const std::string tiny = source_path("tests/data/tiny.json");
  const std::string cache = " --cache-dir " + dir;
  REQUIRE(run_duet("solve " + tiny + " --method exact --generations 3 --plans 3 --quiet --out " +
                   dir + "/p.json" + cache)
              .exit_code == 0);
  const std::string plan = duet::test::read_text(dir + "/p.json");
  auto file = [&](const std::string& name, const std::string& text) {
    std::string args = " ";  // appended: " " + std::string trips GCC 12's -Wrestrict
    args += write(dir + "/" + name, text);
    return args + cache;
  };
  const std::string deep =
      file("deep.json", replaced(plan, "\"instance_fingerprint\": ",
                                 "\"instance_fingerprint\": " + std::string(10000, '[') +
                                     std::string(10000, ']') + ", \"x\": "));
  input_error("verify " + tiny + deep, "instance_fingerprint[0][0]");
  input_error("plot " + tiny + deep + " --out " + dir + "/x.svg", "nested deeper than 64 levels");
  input_error("verify " + tiny + file("dup.json", replaced(plan, "{", "{\"makespan\": 1,")),
              "duplicate key \"makespan\" at the top level");
  // Issue 11: a plan's id 4294967298 was taken as task 2.
  const auto j = nlohmann::json::parse(plan);
  const std::string first = std::to_string(j["sequences"]["A"][0].get<long long>());
  auto seq = j;
  seq["sequences"]["A"][0] = 4294967296LL + std::stoll(first);
  input_error("verify " + tiny + file("id.json", seq.dump()),
              "sequences.A[0]: task id " + std::to_string(4294967296LL + std::stoll(first)) +
                  " is not a 32-bit integer");
  // Issue 11: a schedule ending at 1.8e308 made verify run past 30 s and plot loop.
  for (const std::string makespan : {"1.7976931348623157e308", "1e13", "-1"}) {
    auto huge = j;
    huge["makespan"] = std::stod(makespan);
    const std::string path = file("makespan.json", huge.dump());
    input_error("verify " + tiny + path, "makespan: must be in [0, 1e12] s");
    input_error("plot " + tiny + path + " --kind gantt --out " + dir + "/g.svg",
                "makespan: must be in [0, 1e12] s");
  }
  input_error(
      "verify " + tiny +
          file("overflow.json", replaced(plan, "\"makespan\": ", "\"makespan\": 1.8e308, \"m\": ")),
      "makespan: number 1.8e308 is out of range");
  auto end = j;
  end["schedule"]["A"][0]["end"] = 1.7976931348623157e308;
  input_error(
      "plot " + tiny + file("end.json", end.dump()) + " --kind gantt --out " + dir + "/g.svg",
      "schedule.A[0].end: must be in [0, 1e12] s");
}

TEST_CASE("hostile timed-event problems and TSPLIB files: one short line", "[app]") {
  const std::string dir = duet::test::temp_dir("hostile-other");
  auto file = [&](const std::string& name, const std::string& text) {
    return write(dir + "/" + name, text);
  };
  // Issue 11: 1e99 made the MILP answer "infeasible", 1.7976931348623157e308 aborted in CLP,
  // 1e999 gave a raw json.exception.
  for (const std::string a : {"1e99", "1.7976931348623157e308", "1e999"})
    for (const std::string method : {"milp", "exact"})
      input_error(
          "coordinate --method " + method + " " +
              file("p.json", "{\"A\":[" + a + "],\"B\":[1],\"conflicts\":{\"op_op\":[[1,1]]}}"),
          "p.json: A[0]: ");
  input_error("coordinate " + file("dup.json", R"({"A":[1],"B":[1],"B":[2]})"),
              "dup.json: duplicate key \"B\" at the top level");
  input_error("coordinate " + file("deep.json", "{\"A\":" + std::string(1000000, '[')),
              "deep.json: A[0][0]");

  const std::string rest =
      "TYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 1 0\n3 0 "
      "1\nEOF\n";
  // Issue 11: \r, \x0b and \x1c from a TSPLIB line reached the terminal raw.
  input_error("bound --vehicles 2 --tsplib " + file("cr.tsp",
                                                    "NAME: a\rb\x0b"
                                                    "c\x1c\n" +
                                                        rest),
              "cr.tsp:1: control byte \\x0d");
  input_error(
      "bound --vehicles 2 --tsplib " + file("node.tsp", "NAME: t\n" + replaced(rest, "2 1 0",
                                                                               "2 1\x1c"
                                                                               "0")),
      "node.tsp:7: control byte \\x1c");
  input_error("bound --vehicles 2 --tsplib " +
                  file("long.tsp",
                       "NAME: t\n" + replaced(rest, "2 1 0", "2 1 " + std::string(1 << 20, 'x'))),
              "malformed node line '2 1 xxx");
  input_error(
      "bound --vehicles 2 --tsplib " +
          file("dim.tsp", "NAME: t\n" + replaced(rest, "DIMENSION: 3", "DIMENSION: 1000000")),
      "DIMENSION 1000000 above the limit of 10001 nodes");
  // Issue 11: a non-UTF-8 NAME made `bound --tsplib FILE --json` throw type_error.316.
  const auto r = run_duet("bound --vehicles 2 --json --tsplib " +
                          file("latin1.tsp", "NAME: caf\xe9\n" + rest));
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK(nlohmann::json::parse(r.out)["instance"] == "caf\\xe9");
}
