#include "solvers/search/operators/busy_time.hpp"

namespace duet {
using busy_detail::node;
using busy_detail::work;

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

}  // namespace duet
