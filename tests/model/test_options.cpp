// The options table (core/options.hpp): parsing, ranges, JSON both ways, non-defaults, and
// the tables of the solvers' options.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "core/errors.hpp"
#include "core/options.hpp"
#include "model/conflict_cache.hpp"
#include "solvers/bounds/bounds.hpp"
#include "solvers/pipeline/solve.hpp"

using namespace duet;

namespace {

struct Toy {
  int count = 3;
  double rate = 0.5;
  double limit = std::numeric_limits<double>::infinity();
  bool verbose = false;
  std::string name = "x";
  OptionTable table() {
    return OptionTable("toy")
        .integer("count", count, "a count", 1, 10)
        .number("rate", rate, "a share", 0.0, 1.0, true)
        .number("time_limit", limit, "seconds", 0.0, 1e9, true, true, "s")
        .flag("verbose", verbose, "talk")
        .text("name", name, "a name");
  }
};

OptionTable::Entry& entry(OptionTable& t, const std::string& name) {
  for (auto& e : t.entries())
    if (e.name == name) return e;
  FAIL("no entry " << name);
  throw;
}

}  // namespace

TEST_CASE("options table: parse, range and the option named in every error", "[model][fast]") {
  Toy toy;
  OptionTable t = toy.table();
  entry(t, "count").parse("7");
  CHECK(toy.count == 7);
  entry(t, "rate").parse("0.25");
  CHECK(toy.rate == 0.25);
  entry(t, "time_limit").parse("inf");
  CHECK(std::isinf(toy.limit));
  entry(t, "verbose").parse("true");
  CHECK(toy.verbose);
  auto rejects = [&](const std::string& name, const std::string& value) {
    INFO(name << " = " << value);
    try {
      entry(t, name).parse(value);
      FAIL("accepted");
    } catch (const UsageError& e) {
      CHECK(e.option() == "--" + (name == "time_limit" ? std::string("time-limit") : name));
      CHECK(std::string(e.what()).find('\n') == std::string::npos);
    }
  };
  rejects("count", "0");
  rejects("count", "11");
  rejects("count", "3.5");
  rejects("count", "");
  rejects("count", "99999999999999999999");
  rejects("rate", "0");  // open at 0
  rejects("rate", "nan");
  rejects("rate", "1e400");
  rejects("rate", "0.5x");
  rejects("time_limit", "-inf");
  rejects("verbose", "maybe");
  toy.count = 7;
  toy.count = 5;
  CHECK_NOTHROW(t.validate());
  toy.count = 50;
  CHECK_THROWS_AS(t.validate(), UsageError);
  toy.count = 5;
  CHECK(entry(t, "time_limit").flag() == "--time-limit");
  CHECK(entry(t, "count").range() == "in [1, 10]");
  CHECK(entry(t, "rate").range() == "in (0, 1]");
}

TEST_CASE("options table: JSON both ways and the non-default log", "[model][fast]") {
  Toy a, defaults;
  a.count = 4;
  a.verbose = true;
  const nlohmann::json j = options_json(a);
  CHECK(j["count"] == 4);
  CHECK(j["time_limit"].is_null());  // +inf: no limit
  Toy b;
  b.table().from_json(j);
  CHECK(b.count == 4);
  CHECK(b.verbose);
  CHECK(std::isinf(b.limit));
  CHECK(options_json(b) == j);
  CHECK_THROWS_AS(b.table().from_json({{"cuont", 3}}), UsageError);
  CHECK_THROWS_AS(b.table().from_json({{"count", 30}}), UsageError);
  const auto changed = options_non_defaults(a);
  REQUIRE(changed.size() == 2);
  CHECK(changed[0] == "--count 4 (default 3)");
  CHECK(options_non_defaults(defaults).empty());
}

TEST_CASE("options table: every solver's defaults pass their own validation", "[model][fast]") {
  CHECK_NOTHROW(SolveOptions{}.validate());
  CHECK_NOTHROW(validate_options(BoundOptions{}));
  CHECK_NOTHROW(validate_options(RelationOptions{}));
  SolveOptions o;
  CHECK(o.non_defaults().empty());
  const nlohmann::json s = o.settings();
  CHECK(s["method"] == "memetic");
  CHECK(s.contains("ga"));
  CHECK(s.contains("memetic"));
  CHECK(s["memetic"]["late_acceptance"] == 40);
  // Names are unique across the tables a command binds together.
  std::set<std::string> names;
  const std::vector<OptionTable> tables = o.tables();
  for (const OptionTable& t : tables)
    for (const auto& e : t.entries()) CHECK(names.insert(e.name).second);
  RelationOptions rel;
  const OptionTable relation_table = rel.table();
  for (const auto& e : relation_table.entries()) CHECK(names.insert(e.name).second);
}
