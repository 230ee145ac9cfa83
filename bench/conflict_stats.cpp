#include "bench/conflict_stats.hpp"

#include <cmath>

#include "core/rng.hpp"

namespace duet::bench {

const char* to_string(PairType t) {
  switch (t) {
    case PairType::PosePose:
      return "pose-pose";
    case PairType::PoseMove:
      return "pose-move";
    case PairType::MovePose:
      return "move-pose";
    case PairType::MoveMove:
      return "move-move";
  }
  return "?";
}

double PairDensity::std_error() const {
  if (exact || tested == 0) return 0.0;
  const double p = density();
  return std::sqrt(p * (1.0 - p) / static_cast<double>(tested));
}

namespace {
ArmState random_state(Rng& rng, int nodes, bool pose) {
  if (pose || nodes < 2) {
    const int u = rng.index(nodes);
    return {u, u};
  }
  const int u = rng.index(nodes);
  int v = rng.index(nodes - 1);
  if (v >= u) ++v;
  return {u, v};
}
}  // namespace

std::array<PairDensity, 4> conflict_densities(const Instance& instance,
                                              const ConflictRelation& relation,
                                              std::uint64_t samples_per_type, std::uint64_t seed) {
  const int na = instance.nodes(relation.arms().first).size();
  const int nb = instance.nodes(relation.arms().second).size();
  const auto poses = [](int n) { return static_cast<std::uint64_t>(n); };
  const auto moves = [](int n) { return static_cast<std::uint64_t>(n) * (n - 1) / 2; };
  std::array<PairDensity, 4> out;
  out[0].pairs = poses(na) * poses(nb);
  out[1].pairs = poses(na) * moves(nb);
  out[2].pairs = moves(na) * poses(nb);
  out[3].pairs = moves(na) * moves(nb);
  if (relation.never()) {  // arms that cannot meet: no pair conflicts, known without a test
    for (auto& d : out) d.tested = d.pairs, d.exact = true;
    return out;
  }
  if (relation.dense()) {
    const auto a_states = all_states(na);
    const auto b_states = all_states(nb);
    for (const ArmState a : a_states)
      for (const ArmState b : b_states) {
        auto& d = out[(a.is_pose() ? 0 : 2) + (b.is_pose() ? 0 : 1)];
        ++d.tested;
        d.conflicts += relation.conflict(a, b);
      }
    return out;
  }
  Rng rng(seed);
  for (std::size_t k = 0; k < 4; ++k) {
    auto& d = out[k];
    d.exact = false;
    const bool a_pose = k < 2;
    const bool b_pose = k % 2 == 0;
    for (std::uint64_t s = 0; s < samples_per_type && d.pairs > 0; ++s) {
      const ArmState a = random_state(rng, na, a_pose);
      const ArmState b = random_state(rng, nb, b_pose);
      ++d.tested;
      d.conflicts += relation.conflict_unmemoized(a, b);
    }
  }
  return out;
}

}  // namespace duet::bench
