// The method table (solvers/pipeline/methods.hpp): names round-trip, one row per method in the
// order of --method's choices, and every refusal (arms, closed tours) is one line from the table.
#include <catch2/catch.hpp>

#include <algorithm>

#include "core/errors.hpp"
#include "model/generators.hpp"
#include "solvers/pipeline/methods.hpp"

using namespace duet;

namespace {

Instance with_return_home(const Instance& cell, bool closed) {
  nlohmann::json j = cell.to_json();
  j["return_home"] = closed;
  return Instance::from_json(j);
}

}  // namespace

TEST_CASE("methods: one row per method, names round-trip, the table lists them all",
          "[pipeline][fast]") {
  const auto& specs = method_specs();
  REQUIRE(specs.size() == method_names().size());
  const std::string table = method_table();
  for (std::size_t k = 0; k < specs.size(); ++k) {
    const std::string name(to_string(specs[k].method));
    CHECK(method_names()[k] == name);
    CHECK(method_from_string(name) == specs[k].method);
    CHECK(&method_spec(specs[k].method) == &specs[k]);
    CHECK(specs[k].min_arms >= 2);
    CHECK(specs[k].max_arms <= kMaxArms);
    CHECK(table.find("| " + name + " | ") != std::string::npos);
  }
  // The rows, then a line for each method with an arm limit saying why.
  long limited = 0;
  for (const MethodSpec& s : specs) {
    CHECK(s.arms_reason.empty() == (s.max_arms == kMaxArms));
    if (!s.arms_reason.empty()) {
      ++limited;
      CHECK(table.find(std::string(s.arms_reason)) != std::string::npos);
    }
  }
  const std::string rows = table.substr(0, table.find("\n\n") + 1);
  CHECK(std::count(rows.begin(), rows.end(), '\n') == static_cast<long>(specs.size()) + 2);
  CHECK(std::count(table.begin(), table.end(), '\n') ==
        static_cast<long>(specs.size()) + 2 + 2 * limited);
  CHECK_THROWS_AS(method_from_string("fast"), UsageError);
}

TEST_CASE("methods: refusals follow the table (arms, closed tours), one line each",
          "[pipeline][fast]") {
  const Instance two = random_cell(20, 3, 0.0);
  const Instance three = line_cell(3, 24, 2, 0.0);
  REQUIRE(two.return_home());
  REQUIRE(three.return_home());
  const Instance two_open = with_return_home(two, false);
  const Instance three_open = with_return_home(three, false);
  for (const MethodSpec& s : method_specs()) {
    INFO(to_string(s.method));
    // Closed tours: the arms decide.
    CHECK(method_refusal(two, s.method).has_value() == (s.min_arms > 2));
    CHECK(method_refusal(three, s.method).has_value() == (s.max_arms < 3));
    // Open paths: what the method's closed_tours says.
    const bool open2 = !method_refusal(two_open, s.method);
    CHECK(open2 == (s.closed_tours != NeedsClosedTours::Always));
    const bool open3 = !method_refusal(three_open, s.method);
    CHECK(open3 == (s.max_arms >= 3 && s.closed_tours == NeedsClosedTours::Never));
    for (const Instance* inst : {&two, &three, &two_open, &three_open}) {
      const auto why = method_refusal(*inst, s.method);
      if (!why) {
        CHECK_NOTHROW(check_method_applies(*inst, s.method));
        continue;
      }
      CHECK(why->find('\n') == std::string::npos);
      CHECK(why->rfind(std::string(to_string(s.method)), 0) == 0);  // names the method first
      try {
        check_method_applies(*inst, s.method);
        FAIL("accepted");
      } catch (const UsageError& e) {
        CHECK(e.option() == "--method");
        CHECK(std::string(e.what()) == "--method: " + *why);
      }
    }
  }
  // The rows as they stand: the seed's methods plan two arms; memetic plans open paths with two.
  CHECK(method_spec(Method::SyncGa).max_arms == 2);
  CHECK_FALSE(method_refusal(two_open, Method::Memetic));
  CHECK(method_refusal(three_open, Method::Memetic));
  CHECK(method_refusal(two_open, Method::Relaxation));
}
