#include "solvers/layout/layout.hpp"

#include <cmath>
#include <set>

#include "core/limits.hpp"
#include "core/printable.hpp"

namespace duet {

using nlohmann::json;

const char* to_string(LayoutVary v) {
  return v == LayoutVary::Bases ? "bases" : "board";
}

LayoutVary layout_vary_from_string(const std::string& name) {
  if (name == "bases") return LayoutVary::Bases;
  if (name == "board") return LayoutVary::Board;
  throw UsageError("--vary", "expected bases or board (got \"" + printable(name, 40) + "\")");
}

namespace {

Vec2 rotate(const Vec2& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

constexpr double kRad = kPi / 180.0;

[[noreturn]] void fail(const std::string& field, const std::string& reason) {
  throw InputError(field, reason);
}

void check_object(const json& j, const std::string& path, const std::set<std::string>& allowed) {
  if (!j.is_object()) fail(path, "expected an object");
  for (const auto& [key, _] : j.items())
    if (!allowed.count(key))
      fail(path + "." + (key.empty() ? "\"\"" : printable(key, 60)), "unknown field");
}

// [lo, hi] with lo <= hi, finite and within `limit` in magnitude.
LayoutRange range(const json& j, const std::string& path, double limit) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
    fail(path, "expected [lo, hi]");
  const LayoutRange r{j[0].get<double>(), j[1].get<double>()};
  if (!(std::abs(r.lo) <= limit && std::abs(r.hi) <= limit))
    fail(path, "must lie within [-" + limits::text(limit) + ", " + limits::text(limit) + "]");
  if (!(r.lo <= r.hi)) fail(path, "lo must not exceed hi");
  return r;
}

}  // namespace

Vec2 Placement::task_point(const Vec2& given) const {
  return pivot + rotate(given - pivot, turn.value()) + shift;
}

LayoutSpace::LayoutSpace(const Instance& today, LayoutVary vary, const LayoutRegionDefaults& d) {
  init(today, vary, d);
}

void LayoutSpace::init(const Instance& today, LayoutVary vary, const LayoutRegionDefaults& d) {
  vary_ = vary;
  given_base_.clear();
  for (int a = 0; a < today.num_arms(); ++a) given_base_.push_back(today.arm(a).base);
  pivot_ = Vec2(0.0, 0.0);
  for (const Task& t : today.tasks()) pivot_ += t.point;
  pivot_ /= static_cast<double>(today.num_tasks());
  const double h = d.half_side_mm;
  if (vary == LayoutVary::Bases) {
    for (int a = 0; a < today.num_arms(); ++a) {
      const std::string& arm = today.arm_name(a);
      const Vec2 b = given_base_[a];
      const double y_hi = b.y() <= 0.0 ? std::min(b.y() + h, 0.0) : b.y() + h;
      names_.insert(names_.end(), {arm + ".x", arm + ".y", arm + ".mount_deg"});
      ranges_.insert(ranges_.end(),
                     {{b.x() - h, b.x() + h}, {b.y() - h, y_hi}, {-d.turn_deg, d.turn_deg}});
      today_.insert(today_.end(), {b.x(), b.y(), 0.0});
    }
  } else {
    names_ = {"board.x", "board.y", "board.angle_deg"};
    ranges_ = {{-h, h}, {-h, h}, {-d.board_turn_deg, d.board_turn_deg}};
    today_ = {0.0, 0.0, 0.0};
  }
}

LayoutSpace LayoutSpace::from_spec(const Instance& today, const json& spec, const LayoutVary* vary,
                                   const LayoutRegionDefaults& d) {
  check_object(spec, "layout spec", {"vary", "region"});
  LayoutVary v = LayoutVary::Bases;
  if (spec.contains("vary")) {
    const json& jv = spec.at("vary");
    if (jv != "bases" && jv != "board") fail("vary", "expected \"bases\" or \"board\"");
    v = jv == "bases" ? LayoutVary::Bases : LayoutVary::Board;
  }
  if (vary) v = *vary;
  LayoutSpace space;
  space.init(today, v, d);
  if (!spec.contains("region")) return space;
  const json& region = spec.at("region");
  std::set<std::string> blocks{"board"};
  for (int a = 0; a < today.num_arms(); ++a) {
    if (today.arm_name(a) == "board")
      fail("region", "an arm named \"board\" cannot be told from the board's block: rename it");
    blocks.insert(today.arm_name(a));
  }
  check_object(region, "region", blocks);
  for (int k = 0; k < space.size(); ++k) {
    const std::string& name = space.names_[k];  // "A.x": block "A", key "x"
    const std::string block = name.substr(0, name.rfind('.'));
    const std::string key = name.substr(name.rfind('.') + 1);
    if (!region.contains(block)) continue;
    const json& jb = region.at(block);
    const std::set<std::string> keys = block == "board"
                                           ? std::set<std::string>{"x", "y", "angle_deg"}
                                           : std::set<std::string>{"x", "y", "mount_deg"};
    check_object(jb, "region." + block, keys);
    if (!jb.contains(key)) continue;
    const double limit = key.ends_with("_deg") ? 360.0 : limits::kMaxCoordinate;
    space.ranges_[k] = range(jb.at(key), "region." + name, limit);
  }
  // A block of the other mode is a mistake worth naming, not a silent no-op.
  for (const std::string& block : blocks) {
    const bool used = (v == LayoutVary::Board) == (block == "board");
    if (region.contains(block) && !used)
      fail("region." + block,
           std::string("given, but --vary is ") + to_string(v) + " (it has no effect)");
  }
  return space;
}

bool LayoutSpace::contains(const std::vector<double>& x) const {
  if (x.size() != ranges_.size()) return false;
  for (std::size_t k = 0; k < x.size(); ++k)
    if (!ranges_[k].contains(x[k])) return false;
  return true;
}

std::vector<double> LayoutSpace::clamp(std::vector<double> x) const {
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = std::clamp(x[k], ranges_[k].lo, ranges_[k].hi);
  return x;
}

Placement LayoutSpace::placement(const std::vector<double>& x) const {
  Placement p;
  p.base = given_base_;
  p.mount.assign(given_base_.size(), Radians(0.0));
  p.pivot = pivot_;
  if (vary_ == LayoutVary::Bases) {
    for (std::size_t a = 0; a < given_base_.size(); ++a) {
      p.base[a] = Vec2(x[3 * a], x[3 * a + 1]);
      p.mount[a] = Radians(x[3 * a + 2] * kRad);
    }
  } else {
    p.shift = Vec2(x[0], x[1]);
    p.turn = Radians(x[2] * kRad);
  }
  return p;
}

void LayoutSpace::base_gradient(int arm, std::vector<double>& dx, std::vector<double>& dy) const {
  dx.assign(names_.size(), 0.0);
  dy.assign(names_.size(), 0.0);
  if (vary_ != LayoutVary::Bases) return;
  dx[3 * static_cast<std::size_t>(arm)] = 1.0;
  dy[3 * static_cast<std::size_t>(arm) + 1] = 1.0;
}

void LayoutSpace::mount_gradient(int arm, std::vector<double>& d) const {
  d.assign(names_.size(), 0.0);
  if (vary_ == LayoutVary::Bases) d[3 * static_cast<std::size_t>(arm) + 2] = kRad;
}

void LayoutSpace::task_gradient(const std::vector<double>& x, const Vec2& given,
                                std::vector<double>& dx, std::vector<double>& dy) const {
  dx.assign(names_.size(), 0.0);
  dy.assign(names_.size(), 0.0);
  if (vary_ != LayoutVary::Board) return;
  dx[0] = 1.0;
  dy[1] = 1.0;
  // d/dangle of R(angle) v is R(angle + 90 deg) v.
  const Vec2 w = rotate(given - pivot_, x[2] * kRad + kPi / 2.0);
  dx[2] = w.x() * kRad;
  dy[2] = w.y() * kRad;
}

json LayoutSpace::values_json(const std::vector<double>& x) const {
  json j = json::object();
  for (std::size_t k = 0; k < names_.size(); ++k) j[names_[k]] = x[k];
  return j;
}

json LayoutSpace::region_json() const {
  json region = json::object();
  for (std::size_t k = 0; k < names_.size(); ++k) {
    const std::string& name = names_[k];
    region[name.substr(0, name.rfind('.'))][name.substr(name.rfind('.') + 1)] = {ranges_[k].lo,
                                                                                 ranges_[k].hi};
  }
  return {{"vary", to_string(vary_)}, {"region", region}};
}

Instance apply_layout(const Instance& today, const LayoutSpace& space, const std::vector<double>& x,
                      const std::string& name) {
  if (static_cast<int>(x.size()) != space.size())
    throw std::invalid_argument("apply_layout: wrong number of layout variables");
  for (double v : x)
    if (!std::isfinite(v)) throw InstanceError("layout", "a layout variable is not finite");
  // Edited in the file's own units and read back, so that the cell is exactly what its file
  // says (angles are degrees in the file; adding in radians would not round-trip).
  json j = today.to_json();
  const Placement p = space.placement(x);
  if (space.vary() == LayoutVary::Bases) {
    for (int a = 0; a < today.num_arms(); ++a) {
      json& arm = j["arms"][today.arm_name(a)];
      const double turn_deg = x[3 * static_cast<std::size_t>(a) + 2];
      arm["base"] = {p.base[a].x(), p.base[a].y()};
      for (json& limit : arm["joint_limits_deg"][0]) limit = limit.get<double>() + turn_deg;
      json& home = arm["home"];
      if (home.contains("point")) {
        const Vec2 given(home["point"][0].get<double>(), home["point"][1].get<double>());
        const Vec2 moved = p.base[a] + rotate(given - today.arm(a).base, p.mount[a].value());
        home["point"] = {moved.x(), moved.y()};
      } else {
        home["joints_deg"][0] = home["joints_deg"][0].get<double>() + turn_deg;
      }
    }
  } else {
    for (json& t : j["tasks"]) {
      const Vec2 moved = p.task_point(Vec2(t["x"].get<double>(), t["y"].get<double>()));
      t["x"] = moved.x();
      t["y"] = moved.y();
    }
  }
  if (!name.empty()) j["name"] = name;
  return Instance::from_json(j);
}

}  // namespace duet
