#include "solvers/bounds/cut_separator.hpp"

#include <OsiRowCut.hpp>

#include "solvers/bounds/formulation.hpp"

namespace duet {

std::vector<OsiRowCut> separate_all(const RoutingFormulation& f, const double* sol, double eps,
                                    const Termination& stop,
                                    const std::vector<const CutSeparator*>& extra,
                                    int* extra_count) {
  auto cuts = f.separate(sol, eps, stop);
  for (const CutSeparator* family : extra) {
    auto more = family->separate(f, sol, eps, stop);
    if (extra_count != nullptr) *extra_count += static_cast<int>(more.size());
    cuts.insert(cuts.end(), more.begin(), more.end());
  }
  return cuts;
}

}  // namespace duet
