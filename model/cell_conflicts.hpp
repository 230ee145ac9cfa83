#pragma once
// The shadow-space relations of a K-arm cell (model.md section 3, per pair of arms): one
// ConflictRelation for every pair a < b. A pair whose shadows can never meet (proven by
// shadows_can_meet) gets a disjoint relation that answers false without a test, so a row of
// arms pays only for its neighbours. A two-arm cell has the one relation of A and B.
#include <memory>
#include <vector>

#include "model/conflict.hpp"

namespace duet {

// Every pair a < b of `arms` arms, in pair_index order: (0,1), (0,2), ..., (1,2), ...
std::vector<ArmPair> pairs_of(int arms);

class CellConflicts {
 public:
  // Builds every pair's relation (disjoint ones where the arms cannot meet; a two-arm cell's
  // one relation is always built).
  CellConflicts(const Instance& instance, const ConflictOptions& options);
  // From relations made elsewhere (the disk cache): one per pair, in pair_index order.
  CellConflicts(const Instance& instance, std::vector<std::unique_ptr<ConflictRelation>> pairs);
  // A two-arm cell's conflicts over a relation made elsewhere, not copied: `relation` must
  // outlive the view. Lets every method take CellConflicts, whatever built the relation.
  static CellConflicts view(const Instance& instance, const ConflictRelation& relation);

  [[nodiscard]] int arms() const { return arms_; }
  // Pairs a < b in the order (0,1), (0,2), ..., (0,K-1), (1,2), ...
  [[nodiscard]] int pair_index(int a, int b) const {
    return a * arms_ - a * (a + 1) / 2 + (b - a - 1);
  }
  [[nodiscard]] std::vector<ArmPair> pairs() const;
  // The relation of arms a and b (a < b): side A is arm a.
  [[nodiscard]] const ConflictRelation& pair(int a, int b) const {
    return *relations_[static_cast<std::size_t>(pair_index(a, b))];
  }
  [[nodiscard]] bool can_meet(int a, int b) const { return !pair(a, b).never(); }
  // Do arm a in state sa and arm b in state sb conflict (any two distinct arms, either order)?
  [[nodiscard]] bool conflict(int a, ArmState sa, int b, ArmState sb) const {
    return a < b ? pair(a, b).conflict(sa, sb) : pair(b, a).conflict(sb, sa);
  }
  // Two-arm cells: the relation of A and B, which every two-arm method takes.
  [[nodiscard]] const ConflictRelation& two_arm() const { return *relations_.front(); }

  [[nodiscard]] double build_seconds() const;
  [[nodiscard]] std::uint64_t pair_tests() const;

 private:
  CellConflicts() = default;
  int arms_ = 0;
  std::vector<std::shared_ptr<const ConflictRelation>> relations_;  // owned, or a view's alias
};

}  // namespace duet
