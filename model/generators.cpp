#include "model/generators.hpp"

#include "core/errors.hpp"
#include "core/limits.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/rng.hpp"

namespace duet {

std::vector<ArmModel> paper102_arms() {
  std::vector<ArmModel> arms(2);
  for (int a = 0; a < 2; ++a) {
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

// An arm with its home at tool point `home`; throws if out of reach (a generator bug).
CellArm with_home(std::string name, ArmModel m, Vec2 home) {
  const auto q = inverse(m, home);
  if (!q) throw std::logic_error("generator: home of arm " + name + " out of reach");
  m.home = *q;
  return {std::move(name), m, home};
}

std::vector<CellArm> paper102_cell_arms() {
  const auto models = paper102_arms();
  return {{"A", models[0], Vec2(-650.0, 100.0)}, {"B", models[1], Vec2(650.0, 100.0)}};
}

void check_counts(int arms, int count, double restricted, int min_arms, int max_arms) {
  if (arms < min_arms || arms > max_arms)
    throw UsageError("--arms", "must be in [" + std::to_string(min_arms) + ", " +
                                   std::to_string(max_arms) + "]");
  if (count < 1) throw UsageError("--tasks", "must be >= 1");
  if (count > limits::kMaxTasks)
    throw UsageError("--tasks", "must be at most " + std::to_string(limits::kMaxTasks) +
                                    " (the instance limit)");
  if (!(restricted >= 0.0 && restricted <= 1.0))
    throw UsageError("--restricted", "must be in [0, 1]");
}

void check_cross(double restricted, double cross) {
  if (!(cross >= 0.0 && cross <= 1.0)) throw UsageError("--cross", "must be in [0, 1]");
  if (restricted + cross > 1.0 + 1e-12)
    throw UsageError("--cross",
                     "plus --restricted must be at most 1 (both are fractions of the "
                     "shared tasks)");
}

// Of the arms in `reach`, the one whose base is farthest from p (the first on a tie).
int far_arm(const std::vector<CellArm>& arms, const std::vector<int>& reach, const Vec2& p) {
  int far = reach.front();
  for (int a : reach)
    if ((p - arms[a].model.base).norm() > (p - arms[far].model.base).norm()) far = a;
  return far;
}

// Draws `count` task points uniformly from [x0, x1] x [y0, y1] (rounded to 0.1 mm, so that
// the file shows what was drawn), keeping a point only when some arm may serve it: `may(a, p)`
// says whether arm a is eligible, and an eligible arm serves p when it reaches p with a pose
// that clears every other arm's base disc (such a pose could never be taken). Then, over the
// tasks in a random order (random_cell: all tasks; shared_only: those with two or more arms),
// the first `restricted` of them are given to one of their arms, chosen at random, and the next
// `cross` of them to the far arm (far_arm; no random draw, so cross = 0 draws as before). Points
// fewer than `min_reach` arms reach are drawn again.
template <class May>
std::vector<Task> draw_tasks(const std::vector<CellArm>& arms, int count, std::uint64_t seed,
                             double restricted, double x0, double x1, double y0, double y1,
                             const May& may, bool shared_only, double cross = 0.0,
                             std::size_t min_reach = 1) {
  Rng rng(seed);
  std::vector<Task> tasks;
  std::vector<std::vector<int>> reach;
  while (static_cast<int>(tasks.size()) < count) {
    const Vec2 p(std::round(rng.uniform(x0, x1) * 10.0) / 10.0,
                 std::round(rng.uniform(y0, y1) * 10.0) / 10.0);
    std::vector<int> reaches;
    bool clear = true;
    for (std::size_t a = 0; a < arms.size(); ++a) {
      if (!may(static_cast<int>(a), p)) continue;
      const auto q = inverse(arms[a].model, p);
      if (!q) continue;
      reaches.push_back(static_cast<int>(a));
      const auto mine = shapes(arms[a].model, *q, 0.0);
      for (std::size_t b = 0; b < arms.size(); ++b) {
        if (b == a) continue;
        const ArmModel& o = arms[b].model;
        const Capsule other_base{o.base, o.base, o.base_radius.value()};
        for (const auto& c : mine) clear = clear && clearance(c, other_base) > 0.0;
      }
    }
    if (reaches.size() < min_reach || !clear) continue;
    Task t;
    t.id = static_cast<int>(tasks.size());
    t.point = p;
    // The eligible arms (an eligible arm that does not reach the point serves nothing there).
    t.allowed = ArmSet::none();
    for (std::size_t a = 0; a < arms.size(); ++a)
      if (may(static_cast<int>(a), p)) t.allowed.set(static_cast<int>(a));
    tasks.push_back(t);
    reach.push_back(std::move(reaches));
  }
  std::vector<int> pool;
  for (int i = 0; i < count; ++i)
    if (!shared_only || reach[i].size() > 1) pool.push_back(i);
  const auto restricted_count =
      static_cast<int>(std::lround(restricted * static_cast<double>(pool.size())));
  rng.shuffle(pool.begin(), pool.end());
  for (int k = 0; k < restricted_count; ++k) {
    const auto& r = reach[pool[k]];
    const int arm = r.size() > 1 ? r[rng.index(static_cast<int>(r.size()))] : r[0];
    tasks[pool[k]].allowed = ArmSet::only(arm);
  }
  const auto cross_count =
      std::min(static_cast<int>(pool.size()) - restricted_count,
               static_cast<int>(std::lround(cross * static_cast<double>(pool.size()))));
  for (int k = restricted_count; k < restricted_count + cross_count; ++k)
    tasks[pool[k]].allowed = ArmSet::only(far_arm(arms, reach[pool[k]], tasks[pool[k]].point));
  return tasks;
}

std::string cell_name(std::string stem, int count, std::uint64_t seed, double restricted) {
  stem += std::to_string(count) + "-s" + std::to_string(seed);
  if (restricted > 0.0) stem += "-r" + std::to_string(restricted).substr(0, 4);
  return stem;
}

// paper102's arm A turned by `turn` radians about its base and moved to `base`.
ArmModel turned_a(Vec2 base, double turn) {
  ArmModel m = paper102_arms()[0];
  m.base = base;
  const double deg = to_degrees(Radians(turn));
  m.limits[0] = {degrees(0.0 + deg), degrees(240.0 + deg)};
  return m;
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
  return {"paper102", paper102_cell_arms(), std::move(tasks), Millimetres(0.0), true};
}

Instance random_cell(int count, std::uint64_t seed, double restricted) {
  check_counts(2, count, restricted, 2, 2);
  const auto arms = paper102_cell_arms();
  auto tasks = draw_tasks(
      arms, count, seed, restricted, -1050.0, 1050.0, 150.0, 750.0,
      [](int, const Vec2&) { return true; }, false);
  // Two arms: every task is open to both unless restricted (the file lists no "arms").
  return {cell_name("random", count, seed, restricted), arms, std::move(tasks), Millimetres(0.0),
          true};
}

Instance cross_cell(int count, std::uint64_t seed, double cross, double band) {
  check_counts(2, count, 0.0, 2, 2);
  check_cross(0.0, cross);
  if (!(band > 0.0 && band <= 2100.0)) throw UsageError("--band", "must be in (0, 2100] mm");
  const auto arms = paper102_cell_arms();
  auto tasks = draw_tasks(
      arms, count, seed, 0.0, -band / 2.0, band / 2.0, 300.0, 650.0,
      [](int, const Vec2&) { return true; }, true, cross, 2);
  std::string name = cell_name("cross", count, seed, 0.0);
  if (cross != 1.0) name += "-c" + std::to_string(cross).substr(0, 4);
  if (band != 500.0) name += "-w" + std::to_string(std::lround(band));
  return {name, arms, std::move(tasks), Millimetres(0.0), true};
}

Instance line_cell(int count_arms, int count, std::uint64_t seed, double restricted, double cross) {
  check_counts(count_arms, count, restricted, 2, kMaxArms);
  check_cross(restricted, cross);
  const auto paper = paper102_arms();
  std::vector<CellArm> arms;
  const double first = -300.0 * (count_arms - 1);
  for (int k = 0; k < count_arms; ++k) {
    const Vec2 base(first + 600.0 * k, 0.0);
    if (k == 0 || k == count_arms - 1) {
      ArmModel m = paper[k == 0 ? 0 : 1];
      m.base = base;
      arms.push_back(
          with_home(default_arm_name(k), m, base + Vec2(k == 0 ? -350.0 : 350.0, 100.0)));
    } else {
      ArmModel m = paper[0];
      m.base = base;
      m.limits[0] = {degrees(-60.0), degrees(240.0)};
      arms.push_back(with_home(default_arm_name(k), m, base + Vec2(0.0, 700.0)));
    }
  }
  const double last = -first;
  auto tasks = draw_tasks(
      arms, count, seed, restricted, first - 340.0, last + 340.0, 250.0, 650.0,
      [&](int a, const Vec2& p) { return std::abs(p.x() - arms[a].model.base.x()) <= 450.0; }, true,
      cross);
  std::string name = cell_name("line" + std::to_string(count_arms) + "-", count, seed, restricted);
  if (cross > 0.0) name += "-x" + std::to_string(cross).substr(0, 4);
  return {name, std::move(arms), std::move(tasks), Millimetres(0.0), true};
}

Instance table_cell(int count_arms, int count, std::uint64_t seed, double restricted) {
  check_counts(count_arms, count, restricted, 4, 4);
  std::vector<CellArm> arms;
  for (int k = 0; k < 4; ++k) {
    // Arm k sits on side k (counterclockwise from the bottom) and faces the centre.
    const double facing = kPi / 2.0 + k * kPi / 2.0;
    const Vec2 out(std::cos(facing), std::sin(facing));  // towards the centre
    const Vec2 base = -650.0 * out;
    const double turn = facing - kPi / 2.0;
    // paper102's A home, (-350, 100) from its base when facing +y, turned alike.
    const Vec2 home = base + Vec2(-350.0 * std::cos(turn) - 100.0 * std::sin(turn),
                                  -350.0 * std::sin(turn) + 100.0 * std::cos(turn));
    arms.push_back(
        with_home(default_arm_name(k), turned_a(base, turn),
                  Vec2(std::round(home.x() * 10.0) / 10.0, std::round(home.y() * 10.0) / 10.0)));
  }
  // An arm may serve a task no more than 150 mm farther from its base than the nearest base.
  auto near = [&](int a, const Vec2& p) {
    double nearest = 1e300;
    for (const CellArm& arm : arms) nearest = std::min(nearest, (p - arm.model.base).norm());
    return (p - arms[a].model.base).norm() <= nearest + 150.0;
  };
  auto tasks = draw_tasks(arms, count, seed, restricted, -450.0, 450.0, -450.0, 450.0, near, true);
  return {cell_name("table4-", count, seed, restricted), std::move(arms), std::move(tasks),
          Millimetres(0.0), true};
}

const std::vector<Generator>& generators() {
  static const std::vector<Generator> table{
      {.name = "paper102",
       .help = "the default cell of model.md section 6",
       .make = [](const GeneratorArgs&) { return paper102(); }},
      {.name = "random",
       .help = "random task points over both arms' reach (paper102's arms)",
       .random = true,
       .restricted_help = "fraction of tasks given to one arm only",
       .make = [](const GeneratorArgs& a) { return random_cell(a.tasks, a.seed, a.restricted); }},
      {.name = "cross",
       .help = "random task points between paper102's arms, given to the arm on the far side: "
               "the arms must reach past each other",
       .random = true,
       .cross_help = "fraction of the tasks given to the far arm (the others are open to both)",
       .default_cross = 1.0,
       .band = true,
       .make = [](const GeneratorArgs& a) { return cross_cell(a.tasks, a.seed, a.cross, a.band); }},
      {.name = "line",
       .help = "K arms of paper102's geometry in a row, neighbours sharing a middle region, "
               "tasks on a board in front",
       .random = true,
       .default_arms = 3,
       .arms_help = "number of arms K (2..16)",
       .restricted_help = "fraction of the shared tasks given to one of their arms only",
       .cross_help = "fraction of the shared tasks given to the far one of their arms",
       .make =
           [](const GeneratorArgs& a) {
             return line_cell(a.arms, a.tasks, a.seed, a.restricted, a.cross);
           }},
      {.name = "table",
       .help = "four arms of paper102's geometry around one square table",
       .random = true,
       .default_arms = 4,
       .arms_help = "number of arms (4)",
       .restricted_help = "fraction of the shared tasks given to one of their arms only",
       .make =
           [](const GeneratorArgs& a) {
             return table_cell(a.arms, a.tasks, a.seed, a.restricted);
           }},
  };
  return table;
}

}  // namespace duet
