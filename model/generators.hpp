#pragma once
// Instance generators: the default paper102 cell (model.md section 6) and random cells
// of the same arms for scaling studies.
#include <cstdint>

#include "model/instance.hpp"

namespace duet {

// The two arms of paper102 (bases, links, radii, limits, dynamics, homes).
std::array<ArmModel, kArms> paper102_arms();

// model.md section 6, exactly.
Instance paper102();

// `tasks` points drawn uniformly (duet::Rng, `seed`) from the work table y >= 150 mm,
// |x| <= 1050 mm, y <= 750 mm, kept only where at least one arm reaches the point and
// every reaching arm's pose there clears the other arm's base disc (a task pose that
// hits the other base could never be served). Then `restricted` (a fraction in [0, 1])
// of the tasks, chosen at random, are given to one arm only, chosen at random among the
// arms that reach it.
Instance random_cell(int tasks, std::uint64_t seed, double restricted);

}  // namespace duet
