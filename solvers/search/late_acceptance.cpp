#include "solvers/search/late_acceptance.hpp"

#include <stdexcept>

namespace duet {

LateAcceptance::LateAcceptance(int length, const Cost& start, double epsilon) : epsilon_(epsilon) {
  if (length < 1) throw std::invalid_argument("late acceptance: length must be at least 1");
  slots_.assign(static_cast<std::size_t>(length), start);
}

std::size_t LateAcceptance::slot(long step) const {
  return static_cast<std::size_t>(step) % slots_.size();
}

Cost LateAcceptance::threshold(long step, const Cost& current) const {
  const Cost& late = slots_[slot(step)];
  return better(current, late, epsilon_) ? late : current;
}

void LateAcceptance::record(long step, const Cost& current) {
  slots_[slot(step)] = current;
}

}  // namespace duet
