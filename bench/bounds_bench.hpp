#pragma once
// duet bench-bounds: the routing bounds on mTSPLib (eil51, berlin52, 2 vehicles, optionally 3)
// as a Markdown table; published values shown for reference only.
#include <cstdint>
#include <limits>
#include <string>

namespace duet::bench {

struct BoundsBenchOptions {
  double time_limit = 60.0;
  std::string dir = "instances/tsplib";
  bool three = false;
  std::uint64_t seed = 1;
};

// The table of `duet bench-bounds` on stdout (Markdown); stops after a row cut short by a stop
// request.
void run_bounds_bench(const BoundsBenchOptions& options);

}  // namespace duet::bench
