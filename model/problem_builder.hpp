#pragma once
// Timed-event problems of plans: one at a time, or many related plans as a local search
// evaluates them.
// timed_event_problem() looks up all 4 (n+1)(m+1) pairs in the relation; this builder keeps,
// for a base plan set by the caller, each seen state's conflict bits against the base's chain
// of the other arm. A plan that differs from the base in one arm's sequence then costs
// O(n + m + conflicts) word operations, plus O(n + m) lookups per state it has not seen yet.
// A plan that changes both arms (a move between arms) reads A's rows through the positions B's
// states had in the base chain, so it costs O(n m) bit reads plus O(n) lookups per new B
// state. When the base changes, rows of the base's own states are carried over to the other
// arm's new chain (rebase) rather than recomputed.
// The result equals timed_event_problem().
#include <array>
#include <cstdint>
#include <vector>

#include "model/cell_conflicts.hpp"
#include "model/conflict.hpp"
#include "model/multi_chain.hpp"
#include "model/plan.hpp"
#include "model/timed_event.hpp"

namespace duet {

// The timed-event problem (papers/model.md 4a) of a plan's two arms whose relation is given
// (A and B of a two-arm cell): the chains' durations and every conflict between their
// operations and points, looked up in the relation. Chain A is the pair's first arm.
TimedEventProblem timed_event_problem(const Instance& instance, const ConflictRelation& relation,
                                      const Plan& plan);
// The same from the pair's two sequences (first arm's, second arm's).
TimedEventProblem timed_event_problem(const Instance& instance, const ConflictRelation& relation,
                                      const std::vector<int>& tasks_a,
                                      const std::vector<int>& tasks_b);

// For one pair of arms (the relation's): plans may have more arms, whose sequences are ignored.
// The K-chain timed-event problem (model/multi_chain.hpp) of a plan of any number of arms:
// chain k is arm k's operation chain, and every pair of arms that can meet contributes the
// conflicts of its two chains (timed_event_problem above); pairs that cannot meet have none.
MultiChainProblem multi_chain_problem(const Instance& instance, const CellConflicts& conflicts,
                                      const Plan& plan);

class TimedEventBuilder {
 public:
  TimedEventBuilder(const Instance& instance, const ConflictRelation& relation);

  // The plan whose sequences later plans are compared with (e.g. the search's current plan).
  void set_base(const Plan& base);
  TimedEventProblem build(const Plan& plan);

 private:
  struct Chain {
    std::vector<double> durations;  // operation k (1-based) is durations[k - 1]
    std::vector<ArmState> points;   // point k after operation k, point 0 = home
    std::vector<ArmState> ops;      // ops[k] = state of operation k; ops[0] unused
  };
  // Rows of arm `side`'s states against the base chain of the other arm: bits j of the
  // other arm's points (0..len) and operations (1..len), computed on first use.
  struct Rows {
    std::vector<int> fixed_tasks;  // the other arm's base sequence
    Chain fixed;
    bool valid = false;
    std::size_t words = 0;            // per bit set
    std::vector<std::int32_t> slot;   // per state index of arm `side`: row number, or -1
    std::vector<std::uint32_t> used;  // state indices with a row, to reset `slot`
    std::vector<std::uint64_t> pool;  // 2 * words per row: points, then operations
    // Per state index of the other arm: its bit in a row (a position of `fixed`), or -1;
    // points and operations apart. Made on first use for a fixed chain (build_both).
    std::vector<std::int32_t> point_at, op_at;
    std::vector<ArmState> position_states;  // the states set in them, to reset them
    bool positions = false;
  };

  Chain chain(int side, const std::vector<int>& tasks) const;
  // The instance's arm on side 0 (A) or 1 (B) of the relation.
  [[nodiscard]] int arm_of(int side) const {
    return side == 0 ? relation_->arms().first : relation_->arms().second;
  }
  void rebase(int side, const std::vector<int>& own_tasks, Chain next);
  TimedEventProblem build_both(const Plan& plan);
  const std::uint64_t* row(int side, ArmState s);
  bool conflict(int side, ArmState mine, ArmState other) const;

  const Instance* instance_;
  const ConflictRelation* relation_;
  std::array<Rows, 2> rows_;
  std::vector<ArmState> others_;  // row(): the states looked up, kept to save allocations
  std::vector<std::uint8_t> answers_;
};

}  // namespace duet
