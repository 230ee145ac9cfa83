#pragma once
// CLP and CBC under a Termination (for the bounds' LPs and branch and cut, and the timing MILP).
// CLP: an event handler polls the condition at every simplex iteration
// (so SIGINT/SIGTERM and deadlines stop a long LP solve within one iteration), and CLP's own
// wall-clock limit is set to the time the condition has left, as a second guard. A solve
// stopped this way is not proven optimal; its duals still give a safe bound
// (safe_dual_bound in formulation.hpp).
#include <functional>

#include "core/termination.hpp"

class CbcModel;
class OsiClpSolverInterface;

namespace duet {

// Call before every initialSolve()/resolve(): installs the handler, sets the wall-clock
// limit to stop.remaining_seconds(), and asks for the dual simplex without presolve (whose
// phases have no iteration events).
void limit_clp(OsiClpSolverInterface& si, const Termination& stop);

// Removes the handler and the limit (before handing the solver to CBC, which has its own).
void unlimit_clp(OsiClpSolverInterface& si);

// CBC under a Termination: an event handler stops the branch and bound at its next event
// (node, solution, ...) once the condition stops, or at a node once the time left is shorter
// than three times the longest node so far, and CBC's own wall-clock limit is set to the time the
// condition has left. A search stopped this way proves nothing (CBC's status is "stopped",
// never proven), and it may stop while the condition has not yet fired: report its status from
// the condition, with TimeLimit as the fallback. `on_solution`, if given, is called whenever CBC
// finds a new incumbent (to time it).
void limit_cbc(CbcModel& model, const Termination& stop, std::function<void()> on_solution = {});

}  // namespace duet
