#pragma once
// The interface of a search move (one move per file in this folder) and its counters.
// To add a move: write `my_move.cpp` with a class deriving from Operator and a factory
// `std::unique_ptr<Operator> make_my_move(const Instance&)`, then list the factory in
// registry.cpp (the list's order is the order the local search draws from).
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "model/plan.hpp"
#include "model/rng.hpp"

namespace duet {

// The memetic search plans two-arm cells (its exact timing is the two-chain solver).
inline constexpr int kSearchArms = 2;

// Per-arm busy times (ExactPlanTimer::busy_time: move and work times, no waiting).
using ArmTimes = std::array<double, kSearchArms>;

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
