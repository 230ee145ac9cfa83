#pragma once
// The collision-free relaxation of a cell (model.md section 5): each arm a vehicle with its
// own travel-time matrix and depot (its home), tasks restricted to the arms that serve
// them, work times added to the serving arm. Its optimum bounds every plan's makespan.
#include "model/instance.hpp"
#include "model/routing.hpp"

namespace duet {

// Vehicle k = arm k; routing node 0 = the arm's home, node i = task index i - 1. Legs to
// tasks the arm cannot serve (ineligible) are 1e6 s, so that nothing routes through them.
// Requires return_home (the relaxation's vehicles run closed tours).
RoutingProblem relaxation_of(const Instance& instance);

}  // namespace duet
