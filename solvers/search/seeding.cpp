#include "solvers/search/seeding.hpp"

#include <algorithm>
#include <string>

#include "core/hash.hpp"
#include "model/relaxation.hpp"
#include "solvers/bounds/heuristic.hpp"

namespace duet {

std::vector<Plan> relaxation_plans(const Instance& instance, const RelaxationSeedOptions& options,
                                   const Termination& stop) {
  std::vector<Plan> plans;
  if (!instance.return_home()) return plans;  // the relaxation models closed tours only
  if (stop.should_stop()) return plans;       // its matrices alone take 0.5 s on 3 000 tasks
  const RoutingProblem relaxation = relaxation_of(instance);
  for (int run = 0; run < options.runs && !stop.should_stop(); ++run) {
    HeuristicOptions ho;
    ho.seed = derive_seed(options.seed, "run " + std::to_string(run));
    ho.iterations = options.iterations;
    ho.elite = options.elite;
    const HeuristicResult h = solve_heuristic(relaxation, ho, stop);
    const int arms = instance.num_arms();
    // Every combination of directions up to four arms (16 plans a run), beyond that each arm
    // reversed alone, all forward and all reversed.
    std::vector<unsigned> dirs;
    if (arms <= 4) {
      for (unsigned d = 0; d < 1u << arms; ++d) dirs.push_back(d);
    } else {
      dirs = {0u, (1u << arms) - 1};
      for (int a = 0; a < arms; ++a) dirs.push_back(1u << a);
    }
    for (const RoutingSolution& tours : h.elite) {
      if (tours.tours.size() != static_cast<std::size_t>(arms)) continue;
      for (const unsigned dir : dirs) {
        Plan p(arms);
        for (int a = 0; a < arms; ++a) {
          p.tasks[a] = tours.tours[static_cast<std::size_t>(a)];
          if (dir >> a & 1) std::reverse(p.tasks[a].begin(), p.tasks[a].end());
        }
        if (std::find(plans.begin(), plans.end(), p) == plans.end()) plans.push_back(std::move(p));
      }
    }
  }
  return plans;
}

}  // namespace duet
