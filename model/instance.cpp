#include "model/instance.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include "core/hash.hpp"
#include "core/json_input.hpp"
#include "core/limits.hpp"
#include "core/printable.hpp"

namespace duet {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& field, const std::string& reason) {
  throw InstanceError(field + ": " + reason);
}

// Typed, path-aware access to the JSON tree: every failure names the field.
void check_keys(const json& j, const std::string& path, const std::set<std::string>& allowed) {
  if (!j.is_object()) fail(path.empty() ? "instance" : path, "expected an object");
  for (const auto& [key, _] : j.items())
    if (!allowed.count(key)) {
      // A 1 MB key is not echoed whole; an empty key is shown as "" (a field must be named).
      const std::string shown = key.empty() ? "\"\"" : printable(key, 60);
      fail(path.empty() ? shown : path + "." + shown, "unknown field");
    }
}

const json& member(const json& j, const std::string& path, const char* key) {
  if (!j.contains(key)) fail(path.empty() ? key : path + "." + key, "missing");
  return j.at(key);
}

double number(const json& j, const std::string& path) {
  if (!j.is_number()) fail(path, "expected a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(path, "not a finite number");
  return v;
}

// A number in [lo, hi] (limits.hpp; papers/formats.md, "Limits").
double number_in(const json& j, const std::string& path, double lo, double hi, const char* unit) {
  const double v = number(j, path);
  if (!(v >= lo && v <= hi))
    fail(path, "must be in [" + limits::text(lo) + ", " + limits::text(hi) + "]" +
                   (*unit ? std::string(" ") + unit : "") + " (got " + j.dump() + ")");
  return v;
}

double coordinate(const json& j, const std::string& path) {
  return number_in(j, path, -limits::kMaxCoordinate, limits::kMaxCoordinate, "mm");
}

double length(const json& j, const std::string& path) {
  return number_in(j, path, limits::kMinLength, limits::kMaxLength, "mm");
}

double joint_deg(const json& j, const std::string& path) {
  return number_in(j, path, -limits::kMaxJointDeg, limits::kMaxJointDeg, "deg");
}

Vec2 point(const json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 2) fail(path, "expected an array of 2 numbers");
  return {coordinate(j[0], path + "[0]"), coordinate(j[1], path + "[1]")};
}

ArmModel parse_arm(const json& j, const std::string& path, std::optional<Vec2>& home_point) {
  check_keys(j, path,
             {"base", "links", "radii", "elbow", "joint_limits_deg", "max_speed_deg_s",
              "max_accel_deg_s2", "home"});
  ArmModel arm;
  arm.base = point(member(j, path, "base"), path + ".base");
  const auto& links = member(j, path, "links");
  if (!links.is_array() || links.size() != 2) fail(path + ".links", "expected [L1, L2]");
  arm.link1 = Millimetres(length(links[0], path + ".links[0]"));
  arm.link2 = Millimetres(length(links[1], path + ".links[1]"));

  const std::string rpath = path + ".radii";
  const auto& radii = member(j, path, "radii");
  check_keys(radii, rpath, {"base", "link1", "link2"});
  arm.base_radius = Millimetres(length(member(radii, rpath, "base"), rpath + ".base"));
  arm.link1_radius = Millimetres(length(member(radii, rpath, "link1"), rpath + ".link1"));
  arm.link2_radius = Millimetres(length(member(radii, rpath, "link2"), rpath + ".link2"));

  const auto& elbow = member(j, path, "elbow");
  if (elbow == "positive")
    arm.elbow_sign = 1;
  else if (elbow == "negative")
    arm.elbow_sign = -1;
  else
    fail(path + ".elbow", "expected \"positive\" (q2 > 0) or \"negative\" (q2 < 0)");

  const std::string lpath = path + ".joint_limits_deg";
  const auto& limits = member(j, path, "joint_limits_deg");
  if (!limits.is_array() || limits.size() != 2)
    fail(lpath, "expected [[q1min, q1max], [q2min, q2max]]");
  for (std::size_t k = 0; k < 2; ++k) {
    const std::string p = lpath + "[" + std::to_string(k) + "]";
    if (!limits[k].is_array() || limits[k].size() != 2) fail(p, "expected an array of 2 numbers");
    const double lim[2] = {joint_deg(limits[k][0], p + "[0]"), joint_deg(limits[k][1], p + "[1]")};
    if (!(lim[0] < lim[1])) fail(p, "min must be below max");
    if (lim[1] - lim[0] > 360.0) fail(p, "wider than 360 degrees");
    arm.limits[k] = {degrees(lim[0]), degrees(lim[1])};
  }
  const std::string spath = path + ".max_speed_deg_s";
  const auto& speed = member(j, path, "max_speed_deg_s");
  if (!speed.is_array() || speed.size() != 2) fail(spath, "expected [joint 1, joint 2]");
  for (std::size_t k = 0; k < 2; ++k)
    arm.joints[k].max_speed = degrees(number_in(speed[k], spath + "[" + std::to_string(k) + "]",
                                                limits::kMinSpeed, limits::kMaxSpeed, "deg/s"))
                                  .value();
  if (j.contains("max_accel_deg_s2")) {
    const std::string apath = path + ".max_accel_deg_s2";
    const auto& accel = j.at("max_accel_deg_s2");
    if (!accel.is_array() || accel.size() != 2) fail(apath, "expected [joint 1, joint 2]");
    for (std::size_t k = 0; k < 2; ++k)
      arm.joints[k].max_accel = degrees(number_in(accel[k], apath + "[" + std::to_string(k) + "]",
                                                  limits::kMinAccel, limits::kMaxAccel, "deg/s^2"))
                                    .value();
  }

  const std::string hpath = path + ".home";
  const auto& home = member(j, path, "home");
  check_keys(home, hpath, {"point", "joints_deg"});
  if (home.contains("point") == home.contains("joints_deg"))
    fail(hpath, "give exactly one of \"point\" (a tool point) or \"joints_deg\"");
  if (home.contains("point")) {
    home_point = point(home.at("point"), hpath + ".point");
    const auto q = inverse(arm, *home_point);
    if (!q) fail(hpath + ".point", "not reachable within the joint limits");
    arm.home = *q;
  } else {
    const std::string qpath = hpath + ".joints_deg";
    const auto& joints = home.at("joints_deg");
    if (!joints.is_array() || joints.size() != 2) fail(qpath, "expected an array of 2 numbers");
    const double q[2] = {joint_deg(joints[0], qpath + "[0]"), joint_deg(joints[1], qpath + "[1]")};
    arm.home = {degrees(q[0]).value(), degrees(q[1]).value()};
    if (!within_limits(arm, arm.home)) fail(hpath + ".joints_deg", "outside the joint limits");
  }
  return arm;
}

// `arm_of` maps an arm's name to its index, or -1.
Task parse_task(const json& j, const std::string& path,
                const std::function<int(const std::string&)>& arm_of) {
  check_keys(j, path, {"id", "x", "y", "work", "arms"});
  Task t;
  const auto& id = member(j, path, "id");
  if (!id.is_number_integer()) fail(path + ".id", "expected an integer");
  // Read as 64 bits first: get<int>() would wrap 4294967296 to 0.
  const bool fits = id.is_number_unsigned()
                        ? id.get<std::uint64_t>() <= static_cast<std::uint64_t>(limits::kMaxTaskId)
                        : id.get<std::int64_t>() >= limits::kMinTaskId &&
                              id.get<std::int64_t>() <= limits::kMaxTaskId;
  if (!fits)
    fail(path + ".id", "must be a 32-bit integer, in [" + std::to_string(limits::kMinTaskId) +
                           ", " + std::to_string(limits::kMaxTaskId) + "] (got " + id.dump() + ")");
  t.id = static_cast<int>(id.get<std::int64_t>());
  t.point = {coordinate(member(j, path, "x"), path + ".x"),
             coordinate(member(j, path, "y"), path + ".y")};
  if (j.contains("work"))
    t.work = Seconds(number_in(j.at("work"), path + ".work", 0.0, limits::kMaxWork, "s"));
  if (j.contains("arms")) {
    const auto& arms = j.at("arms");
    if (!arms.is_array() || arms.empty())
      fail(path + ".arms", "expected a non-empty list of arm names");
    t.allowed = ArmSet::none();
    for (const auto& a : arms) {
      const int k = a.is_string() ? arm_of(a.get<std::string>()) : -1;
      if (k < 0) fail(path + ".arms", "unknown arm " + printable(a.dump(), 40));
      t.allowed.set(k);
    }
  }
  return t;
}

ArmNodes build_nodes(const ArmModel& arm, int a, const std::vector<Task>& tasks) {
  ArmNodes n;
  n.task.push_back(-1);
  n.config.push_back(arm.home);
  n.node_of_task.assign(tasks.size(), -1);
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    if (!tasks[t].allowed[a]) continue;
    if (const auto q = inverse(arm, tasks[t].point)) {
      n.node_of_task[t] = n.size();
      n.task.push_back(static_cast<int>(t));
      n.config.push_back(*q);
    }
  }
  const auto size = static_cast<std::size_t>(n.size());
  n.travel.resize(size * size);
  for (std::size_t u = 0; u < size; ++u)
    for (std::size_t v = 0; v < size; ++v)
      n.travel[u * size + v] = travel_time(arm, n.config[u], n.config[v]).value();
  return n;
}

// An angle in degrees as a user would write it: the shortest decimal that converts back to
// exactly the stored radians (240, not 239.99999999999997), so files keep the numbers given
// and round-trip bit for bit.
double given_degrees(double radians) {
  const double d = to_degrees(Radians(radians));
  for (int digits = 1; digits <= 17; ++digits) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.*g", digits, d);
    const double c = std::strtod(buf, nullptr);
    if (degrees(c).value() == radians) return c;
  }
  return d;
}

json arm_json(const ArmModel& arm, const std::optional<Vec2>& home_point) {
  json home;
  if (home_point)
    home["point"] = {home_point->x(), home_point->y()};
  else
    home["joints_deg"] = {given_degrees(arm.home.q1), given_degrees(arm.home.q2)};
  json j = {
      {"base", {arm.base.x(), arm.base.y()}},
      {"links", {arm.link1.value(), arm.link2.value()}},
      {"radii",
       {{"base", arm.base_radius.value()},
        {"link1", arm.link1_radius.value()},
        {"link2", arm.link2_radius.value()}}},
      {"elbow", arm.elbow_sign > 0 ? "positive" : "negative"},
      {"joint_limits_deg",
       {{given_degrees(arm.limits[0].lo.value()), given_degrees(arm.limits[0].hi.value())},
        {given_degrees(arm.limits[1].lo.value()), given_degrees(arm.limits[1].hi.value())}}},
      {"max_speed_deg_s",
       {given_degrees(arm.joints[0].max_speed), given_degrees(arm.joints[1].max_speed)}},
      {"home", home},
  };
  if (arm.joints[0].max_accel > 0.0 || arm.joints[1].max_accel > 0.0)
    j["max_accel_deg_s2"] = {given_degrees(arm.joints[0].max_accel),
                             given_degrees(arm.joints[1].max_accel)};
  return j;
}

}  // namespace

std::string default_arm_name(int arm) {
  return std::string(1, static_cast<char>('A' + arm));
}

Instance::Instance(std::string name, std::vector<CellArm> arms, std::vector<Task> tasks,
                   Millimetres margin, bool return_home)
    : name_(std::move(name)),
      arms_(std::move(arms)),
      tasks_(std::move(tasks)),
      margin_(margin),
      return_home_(return_home) {
  const int k = num_arms();
  if (k < 2 || k > kMaxArms)
    fail("arms",
         "a cell has 2 to " + std::to_string(kMaxArms) + " arms (got " + std::to_string(k) + ")");
  for (int a = 0; a < k; ++a) {
    const std::string& n = arm_name(a);
    // Names appear in flags (--arms A,C), fields ("arms.A.home") and figure labels.
    const bool plain = !n.empty() && n.size() <= 32 && std::all_of(n.begin(), n.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    });
    if (!plain)
      fail("arms." + printable(n, 40), "an arm's name is 1 to 32 letters, digits, '_' or '-'");
    if (a > 0 && !(arm_name(a - 1) < n))
      fail("arms." + n, "arms must be given in the order of their names, each name once");
  }
  if (!(margin_.value() >= 0.0 && margin_.value() <= limits::kMaxLength))
    fail("safety_margin", "must be in [0, " + limits::text(limits::kMaxLength) + "] mm");
  if (tasks_.empty()) fail("tasks", "no tasks");
  if (tasks_.size() > static_cast<std::size_t>(limits::kMaxTasks))
    fail("tasks", std::to_string(tasks_.size()) + " tasks, more than the limit of " +
                      std::to_string(limits::kMaxTasks));
  std::set<int> ids;
  for (std::size_t t = 0; t < tasks_.size(); ++t) {
    if (!ids.insert(tasks_[t].id).second)
      fail("tasks[" + std::to_string(t) + "].id",
           "duplicate task id " + std::to_string(tasks_[t].id));
    for (int a = k; a < 32; ++a) tasks_[t].allowed.set(a, false);  // only arms that exist
  }
  nodes_.resize(static_cast<std::size_t>(k));
  for (int a = 0; a < k; ++a) {
    if (!within_limits(arm(a), arm(a).home))
      fail("arms." + arm_name(a) + ".home", "outside the joint limits");
    nodes_[static_cast<std::size_t>(a)] = build_nodes(arm(a), a, tasks_);
  }
  for (std::size_t t = 0; t < tasks_.size(); ++t) {
    bool served = false;
    for (int a = 0; a < k && !served; ++a) served = serves(a, static_cast<int>(t));
    if (!served) {
      std::ostringstream os;
      os << "task id " << tasks_[t].id << " at (" << tasks_[t].point.x() << ", "
         << tasks_[t].point.y() << ") is reached by no allowed arm";
      fail("tasks[" + std::to_string(t) + "]", os.str());
    }
  }
  // Every arm rests at home while the others work: no two homes may touch.
  for (int b = 1; b < k; ++b)
    for (int a = 0; a < b; ++a) {
      const auto ha = shapes(arm(a), arm(a).home, margin_.value());
      const auto hb = shapes(arm(b), arm(b).home, margin_.value());
      for (const auto& ca : ha)
        for (const auto& cb : hb)
          if (clearance(ca, cb) <= 0.0)
            fail("arms." + arm_name(b) + ".home", "collides with arm " + arm_name(a) + "'s home");
    }
  fingerprint_ = Hasher().str(to_json().dump()).digest();
}

int Instance::arm_index(const std::string& name) const {
  for (int a = 0; a < num_arms(); ++a)
    if (arm_name(a) == name) return a;
  return -1;
}

Instance Instance::from_json(const json& j) {
  check_keys(j, "", {"name", "arms", "safety_margin", "return_home", "tasks"});
  std::string name = "unnamed";
  if (j.contains("name")) {
    if (!j.at("name").is_string()) fail("name", "expected a string");
    name = j.at("name").get<std::string>();
    // A label shown in titles and messages: one short line.
    if (name.size() > 200) fail("name", "longer than 200 bytes");
    if (escape_bytes(name) != name)
      fail("name", "contains a control character (got \"" + printable(name, 60) + "\")");
  }
  const auto& arms = member(j, "", "arms");
  if (!arms.is_object()) fail("arms", "expected an object of arms by name");
  std::vector<CellArm> cell;
  for (const auto& [key, value] : arms.items()) {  // sorted by name
    if (cell.size() == static_cast<std::size_t>(kMaxArms))
      fail("arms", "more than " + std::to_string(kMaxArms) + " arms");
    CellArm arm;
    arm.name = key;
    const std::string shown = key.empty() ? "\"\"" : printable(key, 40);
    arm.model = parse_arm(value, "arms." + shown, arm.home_point);
    cell.push_back(std::move(arm));
  }
  if (cell.size() < 2) fail("arms", "a cell has at least 2 arms");
  const auto arm_of = [&](const std::string& n) {
    for (std::size_t a = 0; a < cell.size(); ++a)
      if (cell[a].name == n) return static_cast<int>(a);
    return -1;
  };
  Millimetres margin{0.0};
  if (j.contains("safety_margin"))
    margin = Millimetres(
        number_in(j.at("safety_margin"), "safety_margin", 0.0, limits::kMaxLength, "mm"));
  bool return_home = true;
  if (j.contains("return_home")) {
    if (!j.at("return_home").is_boolean()) fail("return_home", "expected true or false");
    return_home = j.at("return_home").get<bool>();
  }
  const auto& tasks = member(j, "", "tasks");
  if (!tasks.is_array()) fail("tasks", "expected an array");
  if (tasks.size() > static_cast<std::size_t>(limits::kMaxTasks))
    fail("tasks", std::to_string(tasks.size()) + " tasks, more than the limit of " +
                      std::to_string(limits::kMaxTasks));
  std::vector<Task> parsed;
  for (std::size_t t = 0; t < tasks.size(); ++t)
    parsed.push_back(parse_task(tasks[t], "tasks[" + std::to_string(t) + "]", arm_of));
  return {std::move(name), std::move(cell), std::move(parsed), margin, return_home};
}

Instance Instance::from_text(const std::string& text) {
  return from_json(parse_json_as<InstanceError>(text, "instance"));
}

Instance Instance::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InstanceError(path + ": cannot read the instance file");
  std::ostringstream ss;
  ss << in.rdbuf();
  try {
    return from_text(ss.str());
  } catch (const InstanceError& e) {
    throw InstanceError(path + ": " + e.what());
  }
}

json Instance::to_json() const {
  json tasks = json::array();
  for (const auto& t : tasks_) {
    json jt = {{"id", t.id}, {"x", t.point.x()}, {"y", t.point.y()}};
    if (t.work.value() != 0.0) jt["work"] = t.work.value();
    if (!t.allowed.covers(num_arms())) {
      json names = json::array();
      for (int a = 0; a < num_arms(); ++a)
        if (t.allowed[a]) names.push_back(arm_name(a));
      jt["arms"] = names;
    }
    tasks.push_back(jt);
  }
  json arms = json::object();
  for (const CellArm& a : arms_) arms[a.name] = arm_json(a.model, a.home_point);
  json j = {{"name", name_}, {"arms", arms}, {"return_home", return_home_}, {"tasks", tasks}};
  if (margin_.value() != 0.0) j["safety_margin"] = margin_.value();
  return j;
}

json Instance::node_name(int arm, int node) const {
  if (node == 0) return "home";
  return tasks_[static_cast<std::size_t>(nodes_[arm].task[static_cast<std::size_t>(node)])].id;
}

int Instance::node_of_name(int arm, const json& name, const std::string& field) const {
  if (name == "home") return 0;
  long long id = 0;
  bool ok = name.is_number_integer();
  if (ok) {
    id = name.get<long long>();
  } else if (name.is_string()) {
    const std::string text = name.get<std::string>();
    std::size_t used = 0;
    try {
      id = std::stoll(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    ok = !text.empty() && used == text.size();
  }
  if (!ok) throw InputError(field, "expected a task id or \"home\"");
  // 18446744073709551615 reads as -1 through get<long long>(): check the unsigned value.
  if ((name.is_number_unsigned() &&
       name.get<std::uint64_t>() > static_cast<std::uint64_t>(limits::kMaxTaskId)) ||
      id < limits::kMinTaskId || id > limits::kMaxTaskId)
    throw InputError(field,
                     "task id " +
                         printable(name.is_string() ? name.get<std::string>() : name.dump(), 40) +
                         " is not a 32-bit integer");
  const int t = task_index(static_cast<int>(id));
  if (t < 0) throw InputError(field, "no task with id " + std::to_string(id));
  if (!serves(arm, t))
    throw InputError(field, "arm " + arm_name(arm) + " cannot serve task id " + std::to_string(id));
  return nodes_[arm].node_of_task[static_cast<std::size_t>(t)];
}

int Instance::task_index(int id) const {
  for (std::size_t t = 0; t < tasks_.size(); ++t)
    if (tasks_[t].id == id) return static_cast<int>(t);
  return -1;
}

}  // namespace duet
