#include "solvers/common/coin_stop.hpp"

#include <CbcModel.hpp>
// CbcModel.hpp first: the other Cbc headers rely on its declarations.
#include <CbcEventHandler.hpp>
#include <ClpEventHandler.hpp>
#include <OsiClpSolverInterface.hpp>

#include <algorithm>
#include <chrono>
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

constexpr double kNodeGrowth = 3.0;

class StopCbc : public CbcEventHandler {
 public:
  StopCbc(const Termination& condition, std::function<void()> on_solution)
      : stop_(condition), on_solution_(std::move(on_solution)) {}
  CbcAction event(CbcEvent e) override {
    if ((e == solution || e == heuristicSolution) && on_solution_) on_solution_();
    if (stop_.should_stop()) return stop;
    if (e == node) {
      // A node's LP resolves and cut rounds cannot be interrupted (stopping CLP inside CBC
      // would let it prune a node on a partial LP), and on a large formulation nodes grow as
      // cuts pile up (rat99, 5 vehicles: 4, 15, 28, then 63 s): stop when the time left would
      // not cover kNodeGrowth times the longest node so far.
      const auto now = std::chrono::steady_clock::now();
      if (seen_node_)
        longest_node_ =
            std::max(longest_node_, std::chrono::duration<double>(now - last_node_).count());
      seen_node_ = true;
      last_node_ = now;
      if (stop_.remaining_seconds() < kNodeGrowth * longest_node_) return stop;
    }
    return noAction;
  }
  CbcEventHandler* clone() const override { return new StopCbc(*this); }

 private:
  Termination stop_;
  std::function<void()> on_solution_;
  bool seen_node_ = false;
  std::chrono::steady_clock::time_point last_node_;
  double longest_node_ = 0.0;  // seconds between two node events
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

void limit_cbc(CbcModel& model, const Termination& stop, std::function<void()> on_solution) {
  StopCbc handler(stop, std::move(on_solution));
  model.passInEventHandler(&handler);  // CBC keeps a clone
  model.setUseElapsedTime(true);       // wall clock, like Termination
  const double left = stop.remaining_seconds();
  if (std::isfinite(left)) model.setMaximumSeconds(std::max(0.01, left));
}

}  // namespace duet
