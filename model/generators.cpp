#include "model/generators.hpp"

#include "model/errors.hpp"
#include "model/limits.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "model/rng.hpp"

namespace duet {

std::array<ArmModel, kArms> paper102_arms() {
  std::array<ArmModel, kArms> arms;
  for (int a = 0; a < kArms; ++a) {
    ArmModel& m = arms[a];
    m.base = {a == 0 ? -300.0 : 300.0, 0.0};
    m.link1 = Millimetres(400.0);
    m.link2 = Millimetres(350.0);
    m.base_radius = Millimetres(60.0);
    m.link1_radius = Millimetres(45.0);
    m.link2_radius = Millimetres(35.0);
    m.elbow_sign = a == 0 ? -1 : 1;  // both elbows bend away from the other arm
    m.limits = a == 0 ? std::array<Interval, 2>{Interval{degrees(0), degrees(240)},
                                                Interval{degrees(-150), degrees(-5)}}
                      : std::array<Interval, 2>{Interval{degrees(-60), degrees(180)},
                                                Interval{degrees(5), degrees(150)}};
    for (auto& j : m.joints) j = {degrees(180).value(), degrees(360).value()};
    const auto home = inverse(m, {a == 0 ? -650.0 : 650.0, 100.0});
    if (!home) throw std::logic_error("paper102: home out of reach");
    m.home = *home;
  }
  return arms;
}

namespace {
std::array<std::optional<Vec2>, kArms> paper102_home_points() {
  return {Vec2(-650.0, 100.0), Vec2(650.0, 100.0)};
}
}  // namespace

Instance paper102() {
  std::vector<Task> tasks;
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i <= 16; ++i) {
      Task t;
      t.id = 17 * j + i;
      t.point = {-640.0 + 80.0 * i, 250.0 + 80.0 * j};
      tasks.push_back(t);
    }
  return {"paper102",       paper102_arms(),  paper102_home_points(),
          std::move(tasks), Millimetres(0.0), true};
}

Instance random_cell(int count, std::uint64_t seed, double restricted) {
  if (count < 1) throw UsageError("--tasks", "must be >= 1");
  if (count > limits::kMaxTasks)
    throw UsageError("--tasks", "must be at most " + std::to_string(limits::kMaxTasks) +
                                    " (the instance limit)");
  if (!(restricted >= 0.0 && restricted <= 1.0))
    throw UsageError("--restricted", "must be in [0, 1]");
  const auto arms = paper102_arms();
  Rng rng(seed);
  std::vector<Task> tasks;
  std::vector<std::array<bool, kArms>> reach;
  while (static_cast<int>(tasks.size()) < count) {
    // Rounded to 0.1 mm so that the file shows what the generator drew.
    const Vec2 p(std::round(rng.uniform(-1050.0, 1050.0) * 10.0) / 10.0,
                 std::round(rng.uniform(150.0, 750.0) * 10.0) / 10.0);
    std::array<bool, kArms> reaches{false, false};
    bool clear = true;
    for (int a = 0; a < kArms; ++a) {
      const auto q = inverse(arms[a], p);
      if (!q) continue;
      reaches[a] = true;
      const auto mine = shapes(arms[a], *q, 0.0);
      const Capsule other_base{arms[1 - a].base, arms[1 - a].base, arms[1 - a].base_radius.value()};
      for (const auto& c : mine) clear = clear && clearance(c, other_base) > 0.0;
    }
    if (!(reaches[0] || reaches[1]) || !clear) continue;
    Task t;
    t.id = static_cast<int>(tasks.size());
    t.point = p;
    tasks.push_back(t);
    reach.push_back(reaches);
  }
  const auto restricted_count = static_cast<int>(std::lround(restricted * count));
  std::vector<int> order(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) order[i] = i;
  rng.shuffle(order.begin(), order.end());
  for (int k = 0; k < restricted_count; ++k) {
    Task& t = tasks[order[k]];
    const auto& r = reach[order[k]];
    const int arm = r[0] && r[1] ? rng.index(2) : (r[0] ? 0 : 1);
    t.allowed = {arm == 0, arm == 1};
  }
  std::string name = "random" + std::to_string(count) + "-s" + std::to_string(seed);
  if (restricted > 0.0) name += "-r" + std::to_string(restricted).substr(0, 4);
  return {name, arms, paper102_home_points(), std::move(tasks), Millimetres(0.0), true};
}

}  // namespace duet
