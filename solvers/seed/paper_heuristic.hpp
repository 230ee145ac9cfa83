#pragma once
// The partially asynchronous heuristic of Chung and Hwang (2020), exactly their Eq. (1)-(11)
// and STEP 1-6 (summarized in papers/reproduction.md), with the check their text requires: an arm
// starts its move k+1 early only if that move does not conflict with the other arm's move k.
// Waiting times d_pi(k) are kept per step; start times follow by Eq. (4).
#include <array>
#include <functional>
#include <vector>

#include "solvers/seed/sync_plan.hpp"

namespace duet {

struct PaperTiming {
  std::array<std::vector<double>, kPaperArms> d;  // waiting after step k, Eq. (1)-(2) then (5)-(11)
  std::array<std::vector<double>, kPaperArms> st;  // start of step k, Eq. (4)
  double end = 0.0;                                // END_i of STEP 4
  std::vector<bool> shifted;                       // (3) held and the shift was applied at k
  int exceptional = 0;                             // times the exceptional case (8) was met
  int rejected = 0;                                // times (3) held but the collision check refused
  [[nodiscard]] int desynchronized() const;
};

// Eq. (3): time can be saved at k when one arm waits at k and the other at k+1.
inline double saving_condition(double da_k, double db_k, double da_k1, double db_k1) {
  return da_k * db_k1 + db_k * da_k1;
}

// The numeric core, on step durations t[arm][k] (k = 0..M-1; the paper's k = 1..M).
// `early_ok(k, pi)` answers whether arm pi's step k+1 may overlap the other arm's step k.
PaperTiming partially_asynchronous(const std::array<std::vector<double>, kPaperArms>& t,
                                   const std::function<bool(int k, int pi)>& early_ok);

struct PaperResult {
  PaperTiming timing;
  Schedule schedule;
};

// The heuristic applied to one synchronized plan, with the collision check looked up in the
// relation; the schedule is the paper's START/END times turned into operations.
PaperResult paper_heuristic(const SyncEvaluator& eval, const SyncPlan& plan);

}  // namespace duet
