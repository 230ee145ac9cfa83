#pragma once
// A family of valid inequalities for the three-index formulation (formulation.hpp), separated
// from an LP point: the LP bound (lower_bounds.hpp) adds each family's cuts round by round, next
// to the GSECs, until no family finds a violated one. A new family of cuts is one class
// implementing this, in its own file.
#include <string_view>
#include <vector>

#include "core/termination.hpp"

class OsiRowCut;

namespace duet {

class RoutingFormulation;

class CutSeparator {
 public:
  virtual ~CutSeparator() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  // Cuts violated by `sol` (a column vector of `f`) by more than `eps`; each must be valid for
  // every plan the bound is to hold for. When `stop` fires, the cuts found so far.
  [[nodiscard]] virtual std::vector<OsiRowCut> separate(const RoutingFormulation& f,
                                                        const double* sol, double eps,
                                                        const Termination& stop) const = 0;
};

// One separation round, as the LP bound, the branch and cut's root and its cut generator all
// do it: the GSECs of `f` (exact, by min cut), then each `extra` family's cuts. When given,
// `extra_count` gains the number of cuts that came from the extra families.
[[nodiscard]] std::vector<OsiRowCut> separate_all(const RoutingFormulation& f, const double* sol,
                                                  double eps, const Termination& stop,
                                                  const std::vector<const CutSeparator*>& extra,
                                                  int* extra_count = nullptr);

}  // namespace duet
