#pragma once
// Late-acceptance hill climbing (Burke and Bykov 2017): a candidate is accepted when its
// cost is no worse than the current cost or than the current cost `length` steps ago, which
// lets the search leave the plateaus a makespan objective is made of.
#include <cstddef>
#include <vector>

namespace duet {

// (makespan, busy time), compared lexicographically: between equal makespans the plan with
// less total busy time leaves more room to the next improvement.
struct Cost {
  double makespan = 0.0;
  double busy = 0.0;
};

// x strictly better than y: by more than `epsilon` in makespan, or tied within `epsilon`
// in makespan and better by more than `epsilon` in busy time.
[[nodiscard]] inline bool better(const Cost& x, const Cost& y, double epsilon) {
  return x.makespan < y.makespan - epsilon ||
         (x.makespan <= y.makespan + epsilon && x.busy < y.busy - epsilon);
}

class LateAcceptance {
 public:
  // Every slot starts at `start` (the start plan's cost).
  LateAcceptance(int length, const Cost& start, double epsilon);

  // The cost a candidate must not be worse than at step `step` (0, 1, ...): the worse of
  // `current` and the cost recorded in the step's slot, `length` steps before.
  [[nodiscard]] Cost threshold(long step, const Cost& current) const;
  // Not strictly worse than the threshold (ties within epsilon are accepted).
  [[nodiscard]] bool accepts(const Cost& candidate, const Cost& threshold) const {
    return !better(threshold, candidate, epsilon_);
  }
  // Writes the current cost into the step's slot. The memetic search records only steps
  // whose candidate was timed; a skipped step leaves its slot as it was.
  void record(long step, const Cost& current);

 private:
  [[nodiscard]] std::size_t slot(long step) const;
  std::vector<Cost> slots_;
  double epsilon_;
};

}  // namespace duet
