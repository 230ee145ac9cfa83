#pragma once
// The interface of a search move (one move per file in this folder) and its counters.
// To add a move: write `my_move.cpp` with a class deriving from Operator and a factory
// `std::unique_ptr<Operator> make_my_move(const Instance&)`, then list the factory in
// registry.cpp (the list's order is the order the local search draws from).
#include <algorithm>
#include <array>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>

#include "model/plan.hpp"
#include "model/rng.hpp"

namespace duet {

// Per-arm busy times (PlanTimer::busy_time: move and work times, no waiting), in a fixed-size
// array: the search copies them for every move it tries, without allocating.
class ArmTimes {
 public:
  ArmTimes() = default;
  explicit ArmTimes(int arms) : n_(arms) {}
  ArmTimes(std::initializer_list<double> times) : n_(static_cast<int>(times.size())) {
    std::copy(times.begin(), times.end(), v_.begin());
  }
  friend bool operator==(const ArmTimes& x, const ArmTimes& y) {
    return x.n_ == y.n_ && std::equal(x.v_.begin(), x.v_.begin() + x.n_, y.v_.begin());
  }
  [[nodiscard]] int size() const { return n_; }
  double& operator[](std::size_t a) { return v_[a]; }
  double operator[](std::size_t a) const { return v_[a]; }
  // The busiest arm's time: a lower bound on the makespan.
  [[nodiscard]] double max() const {
    double m = v_[0];
    for (int a = 1; a < n_; ++a) m = std::max(m, v_[static_cast<std::size_t>(a)]);
    return m;
  }
  // The busiest time among the arms other than `arm`.
  [[nodiscard]] double max_except(int arm) const {
    double m = 0.0;
    for (int a = 0; a < n_; ++a)
      if (a != arm) m = std::max(m, v_[static_cast<std::size_t>(a)]);
    return m;
  }
  [[nodiscard]] double sum() const {
    double s = v_[0];
    for (int a = 1; a < n_; ++a) s += v_[static_cast<std::size_t>(a)];
    return s;
  }

 private:
  std::array<double, kMaxArms> v_{};
  int n_ = 0;
};

// Another arm than `arm`, for the moves between two arms: the other one of two arms (no draw,
// as before K arms), else one drawn uniformly from the rest.
inline int other_arm(int arm, int arms, Rng& rng) {
  if (arms == 2) return 1 - arm;
  const int o = rng.index(arms - 1);
  return o >= arm ? o + 1 : o;
}

// What a move did during one memetic run.
//  applied:  the move changed the plan it was given. For a local-search move: it was drawn
//            and its drawn instance applied (a relocate with i == j does not). For ruin and
//            recreate: the recreated child differs from its parent.
//  improved: for a local-search move, the changed plan was accepted and its cost (makespan,
//            then busy time) is strictly better than the current plan's. For ruin and
//            recreate: the child's exact makespan, before the local search, is strictly below
//            its parent's. "Strictly" = by more than MemeticOptions::cost_epsilon.
// Only the local search and the children count; the population fill's random perturbations
// do not.
struct OperatorStats {
  std::string name;
  std::uint64_t applied = 0, improved = 0;
};

class Operator {
 public:
  virtual ~Operator() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  // Draws one random instance of the move from `rng` and applies it to `plan`, starting on
  // arm `arm` (a move on the whole plan ignores it). `busy` holds the plan's per-arm busy
  // times on entry and the changed plan's on return, updated as a delta (equal to the full
  // pass up to rounding). Returns false, with plan and busy untouched, when the drawn
  // instance does not apply (the draws are spent all the same).
  virtual bool apply(Plan& plan, int arm, ArmTimes& busy, Rng& rng) const = 0;
};

}  // namespace duet
