#pragma once
// The timed-event problem (model.md 4a) as a MILP solved by COIN-OR CBC: start-time variables,
// one binary per disjunction, big-M values from variable bounds that are valid for an optimal
// earliest-start schedule (every event of it lies within the sum of all durations, H):
// s_i in [X_{i-1}, H - X_n + X_{i-1}] with X the prefix sums of A's durations, likewise u_j.
// The same formulation times K chains (model/multi_chain.hpp), every chain's starts bounded
// alike with H the sum of all durations of all chains. The bounds hold for K chains by the same
// horizon argument: in the difference-constraint graph of an orientation every arc leaving an
// operation's start weighs at most its duration, so a longest (simple) path from the origin
// weighs at most H; hence e_n <= H for the last op of every chain, and s_i <= e_n - (X_n -
// X_{i-1}) by the chain arcs.
#include <limits>
#include <optional>
#include <string>

#include "core/termination.hpp"
#include "model/multi_chain.hpp"
#include "model/timed_event.hpp"

namespace duet {

struct TimingMilpOptions {
  Termination stop;   // its deadline becomes CBC's time limit
  int log_level = 0;  // CBC's log (0 = silent)
};

// CBC's tolerances are absolute (primal 1e-7, integrality 1e-9) and the big-M values reach the
// horizon H (the sum of all durations): beyond kMilpMaxHorizon seconds a fractional z within
// the integrality tolerance would move an event by more than the verifier's tolerance, and
// beyond about 1e15 the bounds themselves lose the durations (1e99 + 1 == 1e99), which once
// made CBC answer "infeasible" for a feasible problem. The MILP refuses such problems.
inline constexpr double kMilpMaxHorizon = 1e6;

// Why the MILP cannot time `problem` precisely, or nothing.
std::optional<std::string> milp_precision_problem(const TimedEventProblem& problem);
std::optional<std::string> milp_precision_problem(const MultiChainProblem& problem);

// Status Optimal, Infeasible, or TimeLimit/Interrupted (with the incumbent if CBC found one).
// Throws UsageError("--method", ...) when milp_precision_problem() names a reason.
TimedEventSchedule solve_timed_event_milp(const TimedEventProblem& problem,
                                          const TimingMilpOptions& options = {});
// K chains, the same statuses and refusal; the columns are the chains' starts, chain by chain.
MultiChainSchedule solve_multi_chain_milp(const MultiChainProblem& problem,
                                          const TimingMilpOptions& options = {});

}  // namespace duet
