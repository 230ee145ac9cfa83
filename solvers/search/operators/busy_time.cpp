#include "solvers/search/operators/busy_time.hpp"

namespace duet {
namespace {

int node(const ArmNodes& nodes, int task) {
  return nodes.node_of_task[static_cast<std::size_t>(task)];
}

double work(const Instance& instance, int task) {
  return instance.tasks()[static_cast<std::size_t>(task)].work.value();
}

}  // namespace

double arm_busy_time(const Instance& instance, int arm, const std::vector<int>& s) {
  const ArmNodes& nodes = instance.nodes(arm);
  double t = 0.0;
  int at = 0;
  for (const int task : s) {
    const int v = node(nodes, task);
    t += nodes.travel_time(at, v).value() + work(instance, task);
    at = v;
  }
  if (instance.return_home() && !s.empty()) t += nodes.travel_time(at, 0).value();
  return t;
}

double edge_time(const Instance& instance, int arm, const std::vector<int>& s, std::size_t q) {
  if (q == s.size() && (s.empty() || !instance.return_home())) return 0.0;
  const ArmNodes& nodes = instance.nodes(arm);
  const int prev = q == 0 ? 0 : node(nodes, s[q - 1]);
  const int next = q == s.size() ? 0 : node(nodes, s[q]);
  return nodes.travel_time(prev, next).value();
}

double insertion_cost(const Instance& instance, int arm, const std::vector<int>& s, std::size_t q,
                      int t) {
  const ArmNodes& nodes = instance.nodes(arm);
  const int prev = q == 0 ? 0 : node(nodes, s[q - 1]);
  const int v = node(nodes, t);
  const double w = work(instance, t);
  if (q == s.size() && !instance.return_home()) return nodes.travel_time(prev, v).value() + w;
  const int next = q == s.size() ? 0 : node(nodes, s[q]);
  return nodes.travel_time(prev, v).value() + w + nodes.travel_time(v, next).value() -
         nodes.travel_time(prev, next).value();
}

double removal_cost(const Instance& instance, int arm, const std::vector<int>& s, std::size_t i) {
  const ArmNodes& nodes = instance.nodes(arm);
  const int prev = i == 0 ? 0 : node(nodes, s[i - 1]);
  const int v = node(nodes, s[i]);
  const double w = work(instance, s[i]);
  const bool last = i + 1 == s.size();
  if (last && !instance.return_home()) return nodes.travel_time(prev, v).value() + w;
  const int next = last ? 0 : node(nodes, s[i + 1]);
  return nodes.travel_time(prev, v).value() + w + nodes.travel_time(v, next).value() -
         nodes.travel_time(prev, next).value();
}

}  // namespace duet
