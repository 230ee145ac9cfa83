#pragma once
// Shortest paths on complete graphs. dense_shortest_paths: from one node (Dijkstra without a
// heap, O(m^2), which is optimal on a dense graph): the round-trip bound's depot distances
// (lower_bounds.cpp) and the clique cuts' lead-in (collision_cuts.cpp); `cost(u, v)` must be
// >= 0. close_shortest_paths: all pairs (Floyd-Warshall, O(m^3)) in place: the closures of the
// single-vehicle bound (lower_bounds.cpp) and of the route pricing (route_pricing.cpp), for
// matrices that need not be metric.
#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

#include "core/termination.hpp"

namespace duet {

template <class Cost>
std::vector<double> dense_shortest_paths(int m, int source, Cost cost) {
  std::vector<double> dist(static_cast<std::size_t>(m), std::numeric_limits<double>::infinity());
  std::vector<char> done(static_cast<std::size_t>(m), 0);
  dist[static_cast<std::size_t>(source)] = 0.0;
  for (int round = 0; round < m; ++round) {
    int u = -1;
    for (int v = 0; v < m; ++v)
      if (!done[static_cast<std::size_t>(v)] &&
          (u < 0 || dist[static_cast<std::size_t>(v)] < dist[static_cast<std::size_t>(u)]))
        u = v;
    done[static_cast<std::size_t>(u)] = 1;
    for (int v = 0; v < m; ++v)
      if (!done[static_cast<std::size_t>(v)])
        dist[static_cast<std::size_t>(v)] = std::min(
            dist[static_cast<std::size_t>(v)], dist[static_cast<std::size_t>(u)] + cost(u, v));
  }
  return dist;
}

// `d` is a row-major m x m matrix of arc lengths (>= 0); on return d[a m + b] is the shortest
// path from a to b. False, with `d` partly closed, when `stop` fires first (polled once a
// pivot).
inline bool close_shortest_paths(std::vector<double>& d, std::size_t m, const Termination& stop) {
  for (std::size_t c = 0; c < m; ++c) {
    if (stop.should_stop()) return false;
    const double* via = &d[c * m];
    for (std::size_t a = 0; a < m; ++a) {
      const double ac = d[a * m + c];
      double* row = &d[a * m];
      for (std::size_t b = 0; b < m; ++b) row[b] = std::min(row[b], ac + via[b]);
    }
  }
  return true;
}

}  // namespace duet
