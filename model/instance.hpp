#pragma once
// The cell instance (model.md sections 1, 6): K >= 2 named arms and their tasks. Immutable and
// validated on construction; the derived per-arm data (IK of every node, travel-time
// matrix) is computed once here so that no algorithm recomputes or mutates it. Arms are
// numbered 0..K-1 in the order of their names (a JSON object's keys, sorted): "A", "B", ...
#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "model/kinematics.hpp"

namespace duet {

// At most this many arms in a cell (ArmSet is a 32-bit mask; the relations grow as K^2).
inline constexpr int kMaxArms = 16;

// A set of arm indices 0..kMaxArms-1.
class ArmSet {
 public:
  constexpr ArmSet() = default;
  static constexpr ArmSet all() { return ArmSet(~std::uint32_t{0}); }
  static constexpr ArmSet none() { return ArmSet(0); }
  static constexpr ArmSet only(int a) { return ArmSet(std::uint32_t{1} << a); }
  [[nodiscard]] constexpr bool operator[](int a) const { return (bits_ >> a & 1u) != 0; }
  constexpr void set(int a, bool on = true) {
    bits_ = on ? bits_ | std::uint32_t{1} << a : bits_ & ~(std::uint32_t{1} << a);
  }
  // Whether every one of the first `arms` arms is in the set.
  [[nodiscard]] constexpr bool covers(int arms) const {
    const std::uint32_t want = arms >= 32 ? ~std::uint32_t{0} : (std::uint32_t{1} << arms) - 1;
    return (bits_ & want) == want;
  }
  [[nodiscard]] constexpr std::uint32_t bits() const { return bits_; }
  friend constexpr bool operator==(ArmSet, ArmSet) = default;

 private:
  constexpr explicit ArmSet(std::uint32_t bits) : bits_(bits) {}
  std::uint32_t bits_ = ~std::uint32_t{0};
};

struct Task {
  int id = 0;
  Vec2 point{0.0, 0.0};
  Seconds work{0.0};
  ArmSet allowed = ArmSet::all();  // which arms may serve it
};

// One arm as a file gives it: its name, its model, and its home as given (a tool point, or
// none when given in joint angles, kept for to_json).
struct CellArm {
  std::string name;
  ArmModel model;
  std::optional<Vec2> home_point;
};

// The names a generator gives arms when none are chosen: "A", "B", ..., "P".
std::string default_arm_name(int arm);

// An arm's view of the instance: node 0 is home, nodes 1.. are the tasks this arm may
// serve (allowed and reachable), in ascending task order.
struct ArmNodes {
  std::vector<int> task;          // node -> task index (-1 for home)
  std::vector<Config> config;     // node -> joint configuration
  std::vector<int> node_of_task;  // task index -> node, or -1
  std::vector<double> travel;     // size() x size(), seconds, row-major

  [[nodiscard]] int size() const { return static_cast<int>(task.size()); }
  [[nodiscard]] Seconds travel_time(int from, int to) const {
    return Seconds(travel[static_cast<std::size_t>(from) * task.size() + to]);
  }
};

class Instance {
 public:
  // Parses and validates; throws InstanceError naming the field. from_text reads through
  // parse_json (depth limit, duplicate keys); every number must lie within core/limits.hpp.
  static Instance from_json(const nlohmann::json& j);
  static Instance from_text(const std::string& text);
  static Instance load(const std::string& path);

  [[nodiscard]] nlohmann::json to_json() const;

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] int num_arms() const { return static_cast<int>(arms_.size()); }
  [[nodiscard]] const ArmModel& arm(int a) const {
    return arms_[static_cast<std::size_t>(a)].model;
  }
  // The arm's name in files and messages ("A", "B", ...).
  [[nodiscard]] const std::string& arm_name(int a) const {
    return arms_[static_cast<std::size_t>(a)].name;
  }
  // The arm with this name, or -1.
  [[nodiscard]] int arm_index(const std::string& name) const;
  // The home as the file gave it: a tool point, or none when given in joint angles.
  [[nodiscard]] const std::optional<Vec2>& home_point(int a) const {
    return arms_[static_cast<std::size_t>(a)].home_point;
  }
  [[nodiscard]] const ArmNodes& nodes(int a) const { return nodes_[static_cast<std::size_t>(a)]; }
  [[nodiscard]] const std::vector<Task>& tasks() const { return tasks_; }
  [[nodiscard]] int num_tasks() const { return static_cast<int>(tasks_.size()); }
  [[nodiscard]] Millimetres safety_margin() const { return margin_; }
  [[nodiscard]] bool return_home() const { return return_home_; }
  // Task index of a task id, or -1.
  [[nodiscard]] int task_index(int id) const;
  // Whether arm `arm` serves task index `task` (allowed to and reaches it).
  [[nodiscard]] bool serves(int arm, int task) const {
    return nodes_[static_cast<std::size_t>(arm)].node_of_task[static_cast<std::size_t>(task)] >= 0;
  }
  // A node's name in files and messages: "home" or the task's id (a JSON number).
  [[nodiscard]] nlohmann::json node_name(int arm, int node) const;
  // The same name as text ("home" or "17"), for messages and figures.
  [[nodiscard]] std::string node_label(int arm, int node) const {
    return node == 0 ? "home" : node_name(arm, node).dump();
  }
  // The node of arm `arm` a name denotes: "home" or the id of a task the arm serves (as a
  // JSON number or, from a command line, its text). Throws InputError(field, ...).
  [[nodiscard]] int node_of_name(int arm, const nlohmann::json& name,
                                 const std::string& field) const;
  // Stable hash of the whole instance (its canonical JSON), for plans and caches.
  [[nodiscard]] std::uint64_t fingerprint() const { return fingerprint_; }

  // Builds from already-parsed parts (validates like from_json): 2..kMaxArms arms with
  // distinct names, sorted by name here (the order files give).
  Instance(std::string name, std::vector<CellArm> arms, std::vector<Task> tasks, Millimetres margin,
           bool return_home);

 private:
  std::string name_;
  std::vector<CellArm> arms_;
  std::vector<Task> tasks_;
  Millimetres margin_{0.0};
  bool return_home_ = true;
  std::vector<ArmNodes> nodes_;
  std::uint64_t fingerprint_ = 0;
};

}  // namespace duet
