#pragma once
// The cell instance (model.md sections 1, 6): two arms and their tasks. Immutable and
// validated on construction; the derived per-arm data (IK of every node, travel-time
// matrix) is computed once here so that no algorithm recomputes or mutates it.
#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/errors.hpp"
#include "model/kinematics.hpp"

namespace duet {

inline constexpr int kArms = 2;
constexpr char arm_name(int a) {
  return a == 0 ? 'A' : 'B';
}

struct Task {
  int id = 0;
  Vec2 point{0.0, 0.0};
  Seconds work{0.0};
  std::array<bool, kArms> allowed{true, true};  // which arms may serve it
};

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
  // parse_json (depth limit, duplicate keys); every number must lie within model/limits.hpp.
  static Instance from_json(const nlohmann::json& j);
  static Instance from_text(const std::string& text);
  static Instance load(const std::string& path);

  [[nodiscard]] nlohmann::json to_json() const;

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const ArmModel& arm(int a) const { return arms_[a]; }
  // The home as the file gave it: a tool point, or none when given in joint angles.
  [[nodiscard]] const std::optional<Vec2>& home_point(int a) const { return home_points_[a]; }
  [[nodiscard]] const ArmNodes& nodes(int a) const { return nodes_[a]; }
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

  // Builds from already-parsed parts (validates like from_json). `home_points` keeps
  // how each home was given, for to_json.
  Instance(std::string name, std::array<ArmModel, kArms> arms,
           std::array<std::optional<Vec2>, kArms> home_points, std::vector<Task> tasks,
           Millimetres margin, bool return_home);

 private:
  std::string name_;
  std::array<ArmModel, kArms> arms_;
  std::array<std::optional<Vec2>, kArms> home_points_;
  std::vector<Task> tasks_;
  Millimetres margin_{0.0};
  bool return_home_ = true;
  std::array<ArmNodes, kArms> nodes_;
  std::uint64_t fingerprint_ = 0;
};

}  // namespace duet
