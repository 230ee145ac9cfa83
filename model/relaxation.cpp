#include "model/relaxation.hpp"
#include "core/errors.hpp"

#include <stdexcept>

namespace duet {

namespace {
constexpr double kUnusable = 1e6;  // seconds
}

RoutingProblem relaxation_of(const Instance& instance) {
  if (!instance.return_home())
    throw InputError("return_home",
                     "the relaxation of open paths (return_home false) is not supported yet");
  const int n = instance.num_tasks();
  std::vector<VehicleData> vehicles(static_cast<std::size_t>(instance.num_arms()));
  for (int a = 0; a < instance.num_arms(); ++a) {
    const ArmNodes& nodes = instance.nodes(a);
    auto& v = vehicles[a];
    // Legs to tasks the arm cannot serve get a prohibitive (finite) time, so that no
    // shortest-path closure in a bound can route through them.
    v.travel.assign(static_cast<std::size_t>(n + 1),
                    std::vector<double>(static_cast<std::size_t>(n + 1), kUnusable));
    v.eligible.assign(static_cast<std::size_t>(n), false);
    // routing node of arm node u: 0 for home, task index + 1 otherwise
    auto rnode = [&](int u) { return static_cast<std::size_t>(u == 0 ? 0 : nodes.task[u] + 1); };
    for (int u = 0; u < nodes.size(); ++u) {
      if (u > 0) v.eligible[static_cast<std::size_t>(nodes.task[u])] = true;
      for (int w = 0; w < nodes.size(); ++w)
        v.travel[rnode(u)][rnode(w)] = nodes.travel_time(u, w).value();
    }
  }
  std::vector<double> work;
  for (const Task& t : instance.tasks()) work.push_back(t.work.value());
  return {std::move(vehicles), std::move(work), false};
}

}  // namespace duet
