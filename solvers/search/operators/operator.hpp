#pragma once
// The interface of a search move (one move per file in this folder) and its counters.
// A local-search move (LocalMove, after VROOM's gain/apply and PyVRP's evaluate/apply) is drawn,
// evaluated and then applied: draw() picks a random instance, evaluate() gives the busy times it
// would leave without changing the plan, and apply() makes it, so that the search copies a plan
// only for the moves it times. To add a move: write `my_move.cpp` with a class deriving from
// LocalMove and a factory `std::unique_ptr<LocalMove> make_my_move(const Instance&)`, then list
// the factory in registry.cpp (the list's order is the order the local search draws from).
#include <algorithm>
#include <array>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>

#include "core/rng.hpp"
#include "model/plan.hpp"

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

// One drawn instance of a local-search move: the arms and positions it changes (each move
// says which fields it uses).
struct MoveDraw {
  int arm = 0;
  int other = -1;  // the second arm of a move between two arms
  std::size_t i = 0, j = 0, q = 0;
};

// Two distinct positions i, j of the arm's sequence drawn uniformly (relocate, swap); false
// when the arm has fewer than two tasks or the draws coincide.
inline bool draw_two_positions(const Plan& plan, int arm, Rng& rng, MoveDraw& m) {
  const int n = static_cast<int>(plan.tasks[static_cast<std::size_t>(arm)].size());
  if (n < 2) return false;
  const int i = rng.index(n), j = rng.index(n);
  if (i == j) return false;
  m.arm = arm, m.i = static_cast<std::size_t>(i), m.j = static_cast<std::size_t>(j);
  return true;
}

class LocalMove : public Operator {
 public:
  // Draws one random instance on arm `arm` from `rng` into `move`; false when the drawn
  // instance does not apply (the draws are spent all the same).
  virtual bool draw(const Plan& plan, int arm, Rng& rng, MoveDraw& move) const = 0;
  // The busy times the drawn move would leave: `busy` holds the plan's on entry, the moved
  // plan's on return (as a delta); `plan` is not changed.
  virtual void evaluate(const Plan& plan, const MoveDraw& move, ArmTimes& busy) const = 0;
  // Makes the drawn move.
  virtual void apply(Plan& plan, const MoveDraw& move) const = 0;

  // Draw, evaluate, apply (Operator's contract).
  bool apply(Plan& plan, int arm, ArmTimes& busy, Rng& rng) const final {
    MoveDraw move;
    if (!draw(plan, arm, rng, move)) return false;
    evaluate(plan, move, busy);
    apply(plan, move);
    return true;
  }
};

}  // namespace duet
