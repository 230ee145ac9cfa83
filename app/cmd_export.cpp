// duet export INSTANCE: per-arm nodes, IK angles and travel-time matrices as JSON, so
// that other solvers can use duet's instances.
#include "app/command.hpp"
#include "app/common.hpp"
#include "core/hash.hpp"

namespace duet::app {
namespace {

nlohmann::json export_instance(const Instance& instance) {
  nlohmann::json arms;
  for (int a = 0; a < instance.num_arms(); ++a) {
    const ArmNodes& nodes = instance.nodes(a);
    nlohmann::json names = nlohmann::json::array(), joints = nlohmann::json::array(),
                   matrix = nlohmann::json::array();
    for (int u = 0; u < nodes.size(); ++u) {
      names.push_back(instance.node_name(a, u));
      joints.push_back({nodes.config[u].q1, nodes.config[u].q2});
      nlohmann::json row = nlohmann::json::array();
      for (int v = 0; v < nodes.size(); ++v) row.push_back(nodes.travel_time(u, v).value());
      matrix.push_back(row);
    }
    arms[instance.arm_name(a)] = {
        {"nodes", names}, {"joints_rad", joints}, {"travel_time_s", matrix}};
  }
  nlohmann::json tasks = nlohmann::json::array();
  for (int t = 0; t < instance.num_tasks(); ++t) {
    const Task& task = instance.tasks()[t];
    nlohmann::json served = nlohmann::json::array();
    for (int a = 0; a < instance.num_arms(); ++a)
      if (instance.serves(a, t)) served.push_back(instance.arm_name(a));
    tasks.push_back({{"id", task.id},
                     {"x", task.point.x()},
                     {"y", task.point.y()},
                     {"work_s", task.work.value()},
                     {"arms", served}});
  }
  return {{"instance", instance.name()},
          {"fingerprint", to_hex(instance.fingerprint())},
          {"return_home", instance.return_home()},
          {"arms", arms},
          {"tasks", tasks}};
}

const CommandRegistrar reg{
    21, [](CLI::App& app) {
      auto path = std::make_shared<std::string>();
      auto json = std::make_shared<bool>(true);
      auto* sub = app.add_subcommand(
          "export", "per-arm nodes, IK joint angles and travel-time matrices as JSON");
      sub->add_option("instance", *path, "instance JSON file")->required();
      sub->add_flag("--json", *json, "accepted for uniformity: the output is always JSON");
      sub->callback([path, json] { print_json(export_instance(Instance::load(*path))); });
    }};

}  // namespace
}  // namespace duet::app
