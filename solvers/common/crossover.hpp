#pragma once
// Order crossover (OX) on plans of any number of arms, shared by the synchronized GA and the
// memetic search: for each arm a random segment of parent x stays in place, the other tasks follow
// parent y's order on the arm y gave them (so a shared task's arm comes from one parent).
#include "core/rng.hpp"
#include "model/plan.hpp"

namespace duet {

Plan order_crossover(const Instance& instance, const Plan& x, const Plan& y, Rng& rng);

}  // namespace duet
