#pragma once
// Conflict densities per pair type: counted exactly on a dense relation, estimated by
// uniform sampling (with a standard error) on an on-demand one.
#include <array>
#include <cstdint>
#include <string>

#include "model/conflict.hpp"

namespace duet::bench {

enum class PairType { PosePose, PoseMove, MovePose, MoveMove };  // A's state first
inline constexpr std::array<PairType, 4> kPairTypes{PairType::PosePose, PairType::PoseMove,
                                                    PairType::MovePose, PairType::MoveMove};
const char* to_string(PairType t);

struct PairDensity {
  std::uint64_t pairs = 0;   // pairs of this type
  std::uint64_t tested = 0;  // pairs looked at (== pairs when exact)
  std::uint64_t conflicts = 0;
  bool exact = true;
  [[nodiscard]] double density() const {
    return tested ? static_cast<double>(conflicts) / static_cast<double>(tested) : 0.0;
  }
  [[nodiscard]] double std_error() const;  // 0 when exact
};

std::array<PairDensity, 4> conflict_densities(const Instance& instance,
                                              const ConflictRelation& relation,
                                              std::uint64_t samples_per_type, std::uint64_t seed);

}  // namespace duet::bench
