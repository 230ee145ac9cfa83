#pragma once
// The search's moves, in one place: the local-search neighbourhood (registry.cpp lists it)
// and the ruin-and-recreate mutation that makes children.
#include <memory>
#include <vector>

#include "solvers/search/operators/operator.hpp"

namespace duet {

// The local-search moves in the order the search draws them: after drawing the arm, the
// search draws index(size()) and applies that move. Adding a move changes every seeded run.
std::vector<std::unique_ptr<LocalMove>> local_search_moves(const Instance& instance);

struct RuinOptions {
  int min_tasks = 2;  // removes min_tasks + uniform [0, max(1, n / divisor)) tasks
  int divisor = 10;
  double epsilon = 1e-12;  // insertion costs closer than this are ties
};

// Always applies (returns true) even when the recreated plan equals the old one.
std::unique_ptr<Operator> make_ruin_and_recreate(const Instance& instance,
                                                 const RuinOptions& options);

}  // namespace duet
