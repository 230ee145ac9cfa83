#pragma once
// How every solve ended (HiGHS style): a value returned with the result, whether or not the
// result holds a solution. Errors (bad input, bad options, bugs) are not a status: they are
// thrown (core/errors.hpp).
#include <string_view>

namespace duet {

enum class SolveStatus {
  Optimal,         // proven optimal
  Feasible,        // a feasible solution, optimality not proven, the solver ended on its own
  TimeLimit,       // stopped by the time limit (the best solution, if any, is returned)
  IterationLimit,  // a search cut by a limit on its iterations (the memetic's --children); a
                   // GA that ran its --generations ended on its own: Feasible
  Interrupted,     // stopped by SIGINT or SIGTERM (the best solution, if any, is returned)
  Infeasible,      // proven to have no feasible solution
  NotFound,        // no solution found by a method that ended on its own, and no proof that
                   // none exists (a heuristic's starts all deadlock, a GA found no plan)
};

constexpr std::string_view to_string(SolveStatus s) {
  switch (s) {
    case SolveStatus::Optimal:
      return "optimal";
    case SolveStatus::Feasible:
      return "feasible";
    case SolveStatus::TimeLimit:
      return "time_limit";
    case SolveStatus::IterationLimit:
      return "iteration_limit";
    case SolveStatus::Interrupted:
      return "interrupted";
    case SolveStatus::Infeasible:
      return "infeasible";
    case SolveStatus::NotFound:
      return "not_found";
  }
  return "feasible";
}

}  // namespace duet
