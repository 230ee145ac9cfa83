#include "solvers/bounds/clp_stop.hpp"

#include <ClpEventHandler.hpp>
#include <OsiClpSolverInterface.hpp>

#include <cmath>

namespace duet {
namespace {

class StopClp : public ClpEventHandler {
 public:
  explicit StopClp(const Termination& stop) : stop_(stop) {}
  int event(Event e) override {
    // 0 stops the solve (ClpModel::status() 5); other events keep CLP's own handling.
    if (e == endOfIteration && stop_.should_stop()) return 0;
    return ClpEventHandler::event(e);
  }
  ClpEventHandler* clone() const override { return new StopClp(*this); }

 private:
  Termination stop_;
};

}  // namespace

void limit_clp(OsiClpSolverInterface& si, const Termination& stop) {
  // Dual simplex from the start, without presolve: on a large LP, CLP's presolve and its
  // "idiot" crash (chosen for primal starts) run for minutes without an iteration event.
  si.setHintParam(OsiDoPresolveInInitial, false, OsiHintDo);
  si.setHintParam(OsiDoDualInInitial, true, OsiHintDo);
  ClpSimplex* clp = si.getModelPtr();
  const StopClp handler(stop);
  clp->passInEventHandler(&handler);
  const double left = stop.remaining_seconds();
  clp->setMaximumWallSeconds(std::isfinite(left) ? left : -1.0);
}

void unlimit_clp(OsiClpSolverInterface& si) {
  ClpSimplex* clp = si.getModelPtr();
  const ClpEventHandler none;
  clp->passInEventHandler(&none);
  clp->setMaximumWallSeconds(-1.0);
}

}  // namespace duet
