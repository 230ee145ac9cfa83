#pragma once
// The timed-event problem (model.md 4a) as a MILP solved by COIN-OR CBC: start-time variables,
// one binary per disjunction, big-M values from variable bounds that are valid for an optimal
// earliest-start schedule (every event of it lies within the sum of all durations, H):
// s_i in [X_{i-1}, H - X_n + X_{i-1}] with X the prefix sums of A's durations, likewise u_j.
#include <limits>

#include "model/timed_event.hpp"

namespace duet {

struct TimingMilpOptions {
  double time_limit = std::numeric_limits<double>::infinity();  // seconds
  int log_level = 0;                                            // CBC's log (0 = silent)
};

// Status Optimal, Infeasible, or TimeLimit (with the incumbent if CBC found one).
TimedEventSchedule solve_timed_event_milp(const TimedEventProblem& problem,
                                          const TimingMilpOptions& options = {});

}  // namespace duet
