#include "model/cell_conflicts.hpp"

#include <stdexcept>

namespace duet {

std::vector<ArmPair> pairs_of(int arms) {
  std::vector<ArmPair> pairs;
  for (int a = 0; a < arms; ++a)
    for (int b = a + 1; b < arms; ++b) pairs.push_back({a, b});
  return pairs;
}

CellConflicts::CellConflicts(const Instance& instance, const ConflictOptions& options)
    : arms_(instance.num_arms()) {
  for (int a = 0; a < arms_; ++a)
    for (int b = a + 1; b < arms_; ++b)
      // A two-arm cell always builds its one relation, as before K arms.
      relations_.push_back(
          arms_ == 2 || shadows_can_meet(instance, {a, b}, options)
              ? std::make_unique<ConflictRelation>(instance, ArmPair{a, b}, options)
              : ConflictRelation::disjoint(instance, {a, b}, options));
}

CellConflicts::CellConflicts(const Instance& instance,
                             std::vector<std::unique_ptr<ConflictRelation>> pairs)
    : arms_(instance.num_arms()) {
  for (auto& r : pairs) relations_.emplace_back(std::move(r));
  const auto want = pairs_of(arms_);
  if (relations_.size() != want.size())
    throw std::logic_error("cell conflicts: one relation per pair of arms expected");
  for (std::size_t p = 0; p < want.size(); ++p)
    if (!relations_[p] || !(relations_[p]->arms() == want[p]))
      throw std::logic_error("cell conflicts: relations out of pair order");
}

CellConflicts CellConflicts::view(const Instance& instance, const ConflictRelation& relation) {
  if (instance.num_arms() != 2 || !(relation.arms() == ArmPair{0, 1}))
    throw std::logic_error("cell conflicts: a view is of a two-arm cell's one relation");
  CellConflicts c;
  c.arms_ = 2;
  // Aliasing constructor: points at the caller's relation, owns nothing.
  c.relations_.emplace_back(std::shared_ptr<const ConflictRelation>(), &relation);
  return c;
}

std::vector<ArmPair> CellConflicts::pairs() const {
  return pairs_of(arms_);
}

double CellConflicts::build_seconds() const {
  double s = 0.0;
  for (const auto& r : relations_) s += r->build_seconds();
  return s;
}

std::uint64_t CellConflicts::pair_tests() const {
  std::uint64_t n = 0;
  for (const auto& r : relations_) n += r->pair_tests();
  return n;
}

}  // namespace duet
