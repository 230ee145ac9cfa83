#pragma once
// Shortest paths from one node of a complete graph (Dijkstra without a heap, O(m^2), which is
// optimal on a dense graph): the round-trip bound's depot distances (lower_bounds.cpp) and the
// clique cuts' lead-in (collision_cuts.cpp). `cost(u, v)` must be >= 0.
#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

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

}  // namespace duet
