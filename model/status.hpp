#pragma once
// Every solve reports how it ended (HiGHS style).
#include <string_view>

namespace duet {

enum class SolveStatus {
  Optimal,     // proven optimal
  Feasible,    // a feasible solution, optimality not proven
  TimeLimit,   // stopped by the time limit (the best solution, if any, is returned)
  Infeasible,  // proven to have no feasible solution
  Error,
};

constexpr std::string_view to_string(SolveStatus s) {
  switch (s) {
    case SolveStatus::Optimal:
      return "optimal";
    case SolveStatus::Feasible:
      return "feasible";
    case SolveStatus::TimeLimit:
      return "time_limit";
    case SolveStatus::Infeasible:
      return "infeasible";
    case SolveStatus::Error:
      return "error";
  }
  return "error";
}

}  // namespace duet
