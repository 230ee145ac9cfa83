#pragma once
// Cell layout (papers/layout.md): where the arms are mounted, or where the work board lies.
// A layout is a short vector of variables in user units over a box (the mounting region):
//   vary bases:  A.x, A.y (mm), A.mount_deg, B.x, ... for every arm of the cell, by name
//                (3 K variables): base points, and mounting angles that turn each arm's frame
//                (its q1 limits and its home turn with it) relative to the instance as given;
//   vary board:  board.x, board.y (mm), board.angle_deg
//                one rigid motion of every task point: a turn about the tasks' centroid, then a
//                shift; the arms stay.
// The instance as given is the layout `today()` (its own bases, no turn, no shift).
// apply_layout() makes the cell of a layout as a new, validated Instance; the given one is
// never changed.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "model/instance.hpp"

namespace duet {

enum class LayoutVary { Bases, Board };
const char* to_string(LayoutVary v);
LayoutVary layout_vary_from_string(const std::string& name);  // throws UsageError (--vary)

struct LayoutRange {
  double lo = 0.0;
  double hi = 0.0;
  [[nodiscard]] bool fixed() const { return lo == hi; }
  [[nodiscard]] bool contains(double v) const { return lo <= v && v <= hi; }
};

// Defaults of the mounting region (papers/layout.md "Region").
struct LayoutRegionDefaults {
  double half_side_mm = 400.0;   // each base (or the board's shift) within this of today's
  double turn_deg = 180.0;       // mounting angles within +-turn_deg (bases)
  double board_turn_deg = 45.0;  // the board's angle within +-board_turn_deg
};

// The geometry of one layout, derived from the variables.
struct Placement {
  std::vector<Vec2> base;      // per arm: base point, mm
  std::vector<Radians> mount;  // per arm: turn of its frame, relative to the instance
  Vec2 shift{0.0, 0.0};        // board: shift of every task point, mm
  Radians turn{0.0};           // board: turn of every task point about `pivot`
  Vec2 pivot{0.0, 0.0};        // the tasks' centroid in the instance as given
  [[nodiscard]] Vec2 task_point(const Vec2& given) const;
};

class LayoutSpace {
 public:
  // The space of `vary` with the default region around today's layout. Bases: x within
  // +-half_side of today's base; y within +-half_side too, but not above 0 when today's base
  // lies at y <= 0 (duet's cells put the work table at y > 0); mounts within +-turn_deg.
  LayoutSpace(const Instance& today, LayoutVary vary, const LayoutRegionDefaults& d = {});

  // The space from a layout spec (papers/formats.md "Layout spec"): {"vary": ..., "region":
  // {"A": {"x": [lo, hi], "y": ..., "mount_deg": ...}, "B": ..., "board": {...}}}, one block
  // per arm by name. Every range is optional (default as above); lo == hi fixes a variable. `vary`
  // overrides the spec's own when given. Throws InputError naming the field ("region.A.x").
  static LayoutSpace from_spec(const Instance& today, const nlohmann::json& spec,
                               const LayoutVary* vary, const LayoutRegionDefaults& d = {});

  [[nodiscard]] LayoutVary vary() const { return vary_; }
  [[nodiscard]] int size() const { return static_cast<int>(names_.size()); }
  [[nodiscard]] const std::vector<std::string>& names() const { return names_; }
  [[nodiscard]] const std::vector<LayoutRange>& ranges() const { return ranges_; }
  [[nodiscard]] const std::vector<double>& today() const { return today_; }
  [[nodiscard]] bool contains(const std::vector<double>& x) const;
  // The point of the box nearest to x.
  [[nodiscard]] std::vector<double> clamp(std::vector<double> x) const;

  [[nodiscard]] Placement placement(const std::vector<double>& x) const;
  // d(base[a]) / dx, d(mount[a]) / dx, d(task point) / dx (2 rows each, size() columns),
  // per unit of each variable (mm or degree). Task point derivatives depend on the point.
  void base_gradient(int arm, std::vector<double>& dx, std::vector<double>& dy) const;
  void mount_gradient(int arm, std::vector<double>& d) const;
  void task_gradient(const std::vector<double>& x, const Vec2& given, std::vector<double>& dx,
                     std::vector<double>& dy) const;

  // The layout as JSON: {"A.x": ..., ...}.
  [[nodiscard]] nlohmann::json values_json(const std::vector<double>& x) const;
  // The region as JSON (the spec's "region" block, filled in).
  [[nodiscard]] nlohmann::json region_json() const;

 private:
  LayoutSpace() = default;
  void init(const Instance& today, LayoutVary vary, const LayoutRegionDefaults& d);

  LayoutVary vary_ = LayoutVary::Bases;
  std::vector<std::string> names_;
  std::vector<LayoutRange> ranges_;
  std::vector<double> today_;
  std::vector<Vec2> given_base_;
  Vec2 pivot_{0.0, 0.0};
};

// The cell of layout x: bases moved, q1 limits and homes turned by the mounts (a home given
// in joints keeps its angles in the arm's frame, so its q1 turns by the mount; a home given as
// a tool point moves rigidly with the base), or every task point moved with the board. Named
// `name` (default: the given name). Throws InstanceError when that cell does not validate
// (a task nobody reaches, homes that collide, limits beyond +-720 degrees).
Instance apply_layout(const Instance& today, const LayoutSpace& space, const std::vector<double>& x,
                      const std::string& name = "");

}  // namespace duet
