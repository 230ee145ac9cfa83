#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "model/generators.hpp"
#include "model/instance.hpp"
#include "tests/support.hpp"

using namespace duet;

TEST_CASE("paper102 matches model.md section 6", "[model][instance][fast]") {
  const Instance inst = paper102();
  REQUIRE(inst.num_tasks() == 102);
  CHECK(inst.tasks()[0].point == Vec2(-640, 250));
  CHECK(inst.tasks()[101].point == Vec2(640, 650));
  CHECK(inst.tasks()[18].id == 18);
  CHECK(inst.tasks()[18].point == Vec2(-560, 330));  // id = 17 j + i with i = 1, j = 1
  int a = 0, b = 0, both = 0;
  for (int t = 0; t < inst.num_tasks(); ++t) {
    const bool ra = inst.nodes(0).node_of_task[t] >= 0;
    const bool rb = inst.nodes(1).node_of_task[t] >= 0;
    a += ra;
    b += rb;
    both += ra && rb;
  }
  // The counts model.md gives as checked independently of this project.
  CHECK(a == 72);
  CHECK(b == 72);
  CHECK(both == 42);
  // Homes are the IK of the given tool points.
  CHECK((forward(inst.arm(0), inst.arm(0).home).tool - Vec2(-650, 100)).norm() < 1e-9);
  CHECK((forward(inst.arm(1), inst.arm(1).home).tool - Vec2(650, 100)).norm() < 1e-9);
}

TEST_CASE("the committed paper102.json is what the generator writes", "[model][instance][fast]") {
  const Instance file = Instance::load(test::source_path("instances/paper102.json"));
  CHECK(file.fingerprint() == paper102().fingerprint());
  CHECK(file.to_json() == paper102().to_json());
}

TEST_CASE("instances round-trip through JSON", "[model][instance][fast]") {
  const Instance inst = random_cell(40, 5, 0.3);
  const Instance back = Instance::from_json(inst.to_json());
  CHECK(back.fingerprint() == inst.fingerprint());
  for (int a = 0; a < 2; ++a) CHECK(back.nodes(a).travel == inst.nodes(a).travel);
}

TEST_CASE("instance files keep the angles as written", "[model][instance][fast]") {
  const nlohmann::json j = paper102().to_json();
  const auto& limits = j["arms"]["A"]["joint_limits_deg"];
  CHECK(limits[0][1].dump() == "240.0");
  CHECK(j["arms"]["B"]["joint_limits_deg"][0][0].dump() == "-60.0");
  CHECK(j["arms"]["A"]["joint_limits_deg"][1][0].dump() == "-150.0");
  // Any angle written comes back as the same radians, awkward decimals included.
  nlohmann::json odd = j;
  odd["arms"]["A"]["joint_limits_deg"][0][1] = 239.123456789012345;
  odd["arms"]["B"]["max_speed_deg_s"][1] = 1.0 / 3.0;
  const Instance x = Instance::from_json(odd);
  const Instance y = Instance::from_json(x.to_json());
  CHECK(y.fingerprint() == x.fingerprint());
  CHECK(y.arm(0).limits[0].hi.value() == x.arm(0).limits[0].hi.value());
  CHECK(y.arm(1).joints[1].max_speed == x.arm(1).joints[1].max_speed);
}

TEST_CASE("random cells are reproducible and restricted as asked", "[model][instance]") {
  const Instance x = random_cell(100, 42, 0.3);
  const Instance y = random_cell(100, 42, 0.3);
  CHECK(x.to_json() == y.to_json());
  CHECK(random_cell(100, 43, 0.3).to_json() != x.to_json());
  int restricted = 0;
  for (const Task& t : x.tasks()) restricted += !(t.allowed[0] && t.allowed[1]);
  CHECK(restricted == 30);
  // Every task is served by some arm, and an arm never serves a task it is not allowed.
  for (int t = 0; t < x.num_tasks(); ++t) {
    bool any = false;
    for (int a = 0; a < 2; ++a) {
      const bool serves = x.nodes(a).node_of_task[t] >= 0;
      any = any || serves;
      if (serves) CHECK(x.tasks()[t].allowed[a]);
    }
    CHECK(any);
  }
}

TEST_CASE("every bad instance file gives its one-line error naming the field",
          "[model][instance][fast]") {
  std::ifstream manifest(test::source_path("tests/data/bad_instances/expected.txt"));
  std::string line;
  int cases = 0;
  while (std::getline(manifest, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto tab = line.find('\t');
    const std::string file = line.substr(0, tab);
    const std::string expected = line.substr(tab + 1);
    INFO(file);
    const std::string path = test::source_path("tests/data/bad_instances/" + file);
    try {
      (void)Instance::load(path);
      FAIL("accepted " << file);
    } catch (const InstanceError& e) {
      const std::string what = e.what();
      CHECK(what.find(expected) != std::string::npos);
      CHECK(what.find('\n') == std::string::npos);
      CHECK(what.find("json.exception") == std::string::npos);
    }
    ++cases;
  }
  CHECK(cases >= 25);
}

TEST_CASE("the tiny test instance is valid", "[model][instance][fast]") {
  const Instance inst = Instance::load(test::source_path("tests/data/tiny.json"));
  CHECK(inst.num_tasks() == 6);
}

namespace {

// The tiny instance as text with one change: `edit` gets the JSON, or the text is given.
std::string tiny_text() {
  return test::read_text(test::source_path("tests/data/tiny.json"));
}

std::string instance_error(const std::string& text) {
  try {
    (void)Instance::from_text(text);
  } catch (const InstanceError& e) {
    return e.what();
  }
  return "";
}

std::string edited(const std::function<void(nlohmann::json&)>& edit) {
  auto j = nlohmann::json::parse(tiny_text());
  edit(j);
  return j.dump();
}

}  // namespace

TEST_CASE("instance ids must fit in 32 bits", "[model][instance]") {
  // Issue 11: 4294967296 was exported as 0, 2147483648 as -2147483648.
  for (const std::string id : {"4294967296", "2147483648", "-2147483649", "18446744073709551615"}) {
    INFO(id);
    std::string text = tiny_text();
    text.replace(text.find("\"id\": 0"), 7, "\"id\": " + id);
    const std::string e = instance_error(text);
    CHECK(e.rfind("tasks[0].id: must be a 32-bit integer", 0) == 0);
    CHECK(e.find("(got " + id + ")") != std::string::npos);
  }
  std::string text = tiny_text();
  text.replace(text.find("\"id\": 0"), 7, "\"id\": 2147483647");
  CHECK(instance_error(text).empty());
}

TEST_CASE("instance numbers are finite and within the documented limits", "[model][instance]") {
  // Issue 11: max_speed 5e-324 surfaced as "routing problem: vehicle 0 travel(0,2) is negative
  // or not finite"; a work time of 1.8e308 as "internal error: ... failed verification".
  CHECK(instance_error(edited([](auto& j) {
          j["arms"]["A"]["max_speed_deg_s"][0] = 5e-324;
        })).rfind("arms.A.max_speed_deg_s[0]: must be in [0.001, 1e6] deg/s (got 5e-324)", 0) == 0);
  CHECK(instance_error(edited([](auto& j) {
          j["tasks"][2]["work"] = 1.7e308;
        })).rfind("tasks[2].work: must be in [0, 1e7] s", 0) == 0);
  std::string text = tiny_text();
  text.replace(text.find("\"x\": 71.3"), 9, "\"x\": 71.3, \"work\": 1.8e308");
  CHECK(instance_error(text).rfind("instance: tasks[1].work: number 1.8e308 is out of range", 0) ==
        0);
  CHECK(instance_error(edited([](auto& j) {
          j["arms"]["B"]["max_accel_deg_s2"][1] = 1e300;
        })).rfind("arms.B.max_accel_deg_s2[1]: must be in [0.001, 1e6] deg/s^2", 0) == 0);
  CHECK(instance_error(edited([](auto& j) {
          j["tasks"][0]["x"] = -2e6;
        })).rfind("tasks[0].x: must be in [-1e6, 1e6] mm", 0) == 0);
  CHECK(instance_error(edited([](auto& j) {
          j["arms"]["A"]["links"][1] = 1e-300;
        })).rfind("arms.A.links[1]: must be in [0.001, 1e6] mm", 0) == 0);
  CHECK(instance_error(edited([](auto& j) {
          j["arms"]["A"]["radii"]["base"] = 1e7;
        })).rfind("arms.A.radii.base: must be in [0.001, 1e6] mm", 0) == 0);
  CHECK(instance_error(edited([](auto& j) {
          j["arms"]["A"]["base"][0] = 1e300;
        })).rfind("arms.A.base[0]: must be in [-1e6, 1e6] mm", 0) == 0);
  CHECK(instance_error(edited([](auto& j) {
          j["arms"]["B"]["home"]["point"][1] = -1e9;
        })).rfind("arms.B.home.point[1]: must be in [-1e6, 1e6] mm", 0) == 0);
  CHECK(instance_error(edited([](auto& j) {
          j["arms"]["A"]["joint_limits_deg"][0] = {-1e300, -1e300 + 1};
        })).rfind("arms.A.joint_limits_deg[0][0]: must be in [-720, 720] deg", 0) == 0);
  CHECK(instance_error(edited([](auto& j) {
          j["safety_margin"] = 1e20;
        })).rfind("safety_margin: must be in [0, 1e6] mm", 0) == 0);
  CHECK(instance_error(edited([](auto& j) {
          j["name"] = "two\nlines";
        })).rfind("name: contains a control character (got \"two\\x0alines\")", 0) == 0);
  // The limits themselves are accepted.
  CHECK(instance_error(edited([](auto& j) {
          j["arms"]["A"]["max_speed_deg_s"] = {0.001, 1e6};
          j["arms"]["A"]["max_accel_deg_s2"] = {0.001, 1e6};
          j["tasks"][0]["work"] = 1e7;
        })).empty());
}

TEST_CASE("instance JSON: depth, duplicates, odd keys, size: one short line", "[model][instance]") {
  // Issue 11: 10 000 nested arrays inside an unknown key overflowed the stack.
  std::string text = tiny_text();
  const std::string deep = "\"deep\": " + std::string(10000, '[') + std::string(10000, ']') + ",";
  text.insert(text.find('{') + 1, deep);
  std::string e = instance_error(text);
  CHECK(e.rfind("instance: deep[0][0]", 0) == 0);
  CHECK(e.find("nested deeper than 64 levels") != std::string::npos);
  CHECK(e.size() < 400);
  // Issue 11: duplicate keys were accepted, the last one winning.
  text = tiny_text();
  text.replace(text.find("\"id\": 3"), 7, "\"id\": 3, \"id\": 9");
  CHECK(instance_error(text) == "instance: tasks[3]: duplicate key \"id\"");
  // Issue 11: an unknown key with a newline gave a two-line error, a 1 MB key a 1 MB line.
  e = instance_error(edited([](auto& j) { j["arms"]["A"]["bad\nkey"] = 1; }));
  CHECK(e == "arms.A.bad\\x0akey: unknown field");
  e = instance_error(edited([](auto& j) { j[std::string(1 << 20, 'k')] = 1; }));
  CHECK(e.size() < 200);
  CHECK(e.find(": unknown field") != std::string::npos);
  // Found by fuzz_instance: an empty key gave ": unknown field", naming nothing.
  CHECK(instance_error(edited([](auto& j) { j[""] = 1; })) == "\"\": unknown field");
  CHECK(instance_error(edited([](auto& j) { j["arms"]["A"][""] = 1; })) ==
        "arms.A.\"\": unknown field");
  // More tasks than the limit: refused before any per-task work.
  e = instance_error(edited([](auto& j) {
    for (int t = 6; t <= 5000; ++t) j["tasks"].push_back({{"id", t}, {"x", 71.3}, {"y", 281.0}});
  }));
  CHECK(e == "tasks: 5001 tasks, more than the limit of 5000");
}

TEST_CASE("every shipped instance still loads", "[model][instance]") {
  int files = 0;
  for (const auto& dir : {"instances", "tests/data"})
    for (const auto& entry : std::filesystem::directory_iterator(test::source_path(dir)))
      if (entry.path().extension() == ".json") {
        INFO(entry.path());
        CHECK_NOTHROW(Instance::load(entry.path().string()));
        ++files;
      }
  CHECK(files >= 2);
  // The generator stays inside the limits (it builds through the same constructor).
  CHECK_NOTHROW(Instance::from_json(random_cell(300, 3, 0.5).to_json()));
}
