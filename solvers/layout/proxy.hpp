#pragma once
// The cheap stand-in for a layout's cycle time that the global stage minimizes: the
// collision-free relaxation's heuristic makespan (model.md 5), from a short routing-heuristic
// run with a fixed seed, so that the same layout always gets the same value. Layouts that
// break a constraint (a task no allowed arm reaches within its limits, bases closer than
// their discs and the margin, homes that collide, a task whose every serving pose hits the
// other base) get a penalty instead: twice today's proxy (or, when today's layout is itself
// infeasible, twice a bound on every feasible proxy) plus the size of the violation, so the
// search is pulled back towards feasible layouts (papers/layout.md section 3).
#include <cstdint>
#include <limits>
#include <vector>

#include "core/termination.hpp"
#include "model/instance.hpp"
#include "solvers/layout/layout.hpp"

namespace duet {

struct ProxyOptions {
  std::uint64_t seed = 1;
  long iterations = 200;  // ruin-and-recreate iterations of each proxy run
};

struct ProxyValue {
  bool feasible = false;
  double value = std::numeric_limits<double>::infinity();  // relaxation heuristic makespan, s
  double violation = 0.0;                                  // > 0 when not feasible
  std::vector<std::vector<int>> tours;                     // per arm, task indices
};

// How far layout x is from reaching every task and keeping the bases apart: 0 when each task
// is within the joint limits of one of its allowed arms and the base discs (with margin) are
// apart. Otherwise the sum over tasks of the best allowed arm's reach excess (|cos q2| beyond
// 1) plus angle distance to the limits (rad), plus the base overlap as a fraction.
double layout_violation(const Instance& today, const LayoutSpace& space,
                        const std::vector<double>& x);
// The reach check: layout_violation(x) == 0, stopping at the first task out of reach. Cheap
// (no cell is built, no heuristic run), so the baselines use it to skip layouts before the
// proxy; a layout that passes may still be infeasible (homes, the other base, limits).
bool layout_reaches(const Instance& today, const LayoutSpace& space, const std::vector<double>& x);

// Tasks of `cell` that no serving arm can hold without hitting the other arm's base disc
// (with the margin): no plan can serve them.
int unservable_tasks(const Instance& cell);

// The closed tours' busy time in `cell` (travel and work, the slower arm): the relaxation's
// objective for fixed sequences. +infinity when an arm cannot serve a task of its tour there.
double tours_busy_time(const Instance& cell, const std::vector<std::vector<int>>& tours);

class LayoutProxy {
 public:
  // Evaluates today's layout once, under `stop` (cut short, its value is the heuristic's tours
  // so far: still a feasible proxy value, but not the deterministic one).
  LayoutProxy(const Instance& today, const LayoutSpace& space, const ProxyOptions& options,
              const Termination& stop = Termination::never());

  [[nodiscard]] ProxyValue evaluate(const std::vector<double>& x,
                                    const Termination& stop = Termination::never()) const;
  // The value the global stage minimizes: the proxy, or the penalty when infeasible.
  [[nodiscard]] double penalized(const ProxyValue& v) const {
    return v.feasible ? v.value : penalty_ + v.violation;
  }
  // The reach check (layout_reaches) on today's cell: not an evaluation.
  [[nodiscard]] bool reaches(const std::vector<double>& x) const {
    return layout_reaches(*instance_, *space_, x);
  }
  [[nodiscard]] double today_value() const { return today_.value; }
  [[nodiscard]] const ProxyValue& today() const { return today_; }
  [[nodiscard]] long evaluations() const { return evaluations_; }
  [[nodiscard]] double seconds() const { return seconds_; }

 private:
  const Instance* instance_;  // today's cell
  const LayoutSpace* space_;
  ProxyOptions options_;
  ProxyValue today_;
  double penalty_ = 0.0;
  mutable long evaluations_ = 0;
  mutable double seconds_ = 0.0;
};

}  // namespace duet
