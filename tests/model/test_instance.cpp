#include <catch2/catch.hpp>
#include <fstream>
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
  for (int a = 0; a < kArms; ++a) CHECK(back.nodes(a).travel == inst.nodes(a).travel);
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
    for (int a = 0; a < kArms; ++a) {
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
    }
    ++cases;
  }
  CHECK(cases >= 25);
}

TEST_CASE("the tiny test instance is valid", "[model][instance][fast]") {
  const Instance inst = Instance::load(test::source_path("tests/data/tiny.json"));
  CHECK(inst.num_tasks() == 6);
}
