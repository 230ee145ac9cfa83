#pragma once
// Local moves of the routing heuristic on candidate lists: each node's nearest nodes (by the
// smallest travel time of any vehicle) bound the moves tried, so a pass over a tour costs
// O(tour length * neighbours) instead of O(tour length^2). Costs are always the vehicle's own
// matrix; a move that would give a task to an ineligible vehicle is never tried.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "model/routing.hpp"

namespace duet {

class TourMoves {
 public:
  TourMoves(const RoutingProblem& p, std::size_t neighbours);

  // Nearest tasks of `task` (0-based ids, nearest first, the task itself excluded).
  [[nodiscard]] const std::vector<int>& task_neighbours(int task) const {
    return task_neighbours_[static_cast<std::size_t>(task)];
  }
  // Extra time of vehicle k when task t goes before position pos of route r (r.size(): at the
  // end), its work included.
  [[nodiscard]] double insertion_delta(int k, const std::vector<int>& r, int pos, int t) const;

  // One pass of 2-opt (a segment reversed) / or-opt (one to three consecutive tasks moved,
  // maybe reversed) on vehicle k's tour; every improving move found is applied. True if the
  // tour got shorter.
  bool two_opt(int k, std::vector<int>& r);
  bool or_opt(int k, std::vector<int>& r);

  // The best move between two tours by the leximax of the vehicle times (the times sorted in
  // decreasing order, compared lexicographically): relocate a task next to a neighbour,
  // exchange two neighbouring tasks, or 2-opt* (two tours swap their tails, joined at a
  // neighbour pair). Applies it and updates `times`; false if none improves.
  bool best_between_tours(std::vector<std::vector<int>>& routes, std::vector<double>& times);

 private:
  // Where each task is: its tour and its position there.
  struct Where {
    std::vector<int> route_of, at;
  };
  // The three neighbourhoods of best_between_tours, in its order; each makes the first
  // improving move it finds (and re-times both tours) and says whether it did.
  bool relocate_between(std::vector<std::vector<int>>& routes, std::vector<double>& times,
                        const Where& w);
  bool exchange_between(std::vector<std::vector<int>>& routes, std::vector<double>& times,
                        const Where& w);
  bool two_opt_star(std::vector<std::vector<int>>& routes, std::vector<double>& times,
                    const Where& w);
  [[nodiscard]] double d(int k, int a, int b) const { return p_.travel(k, a, b); }
  // Node at position i of r, the depot (0) before the first and after the last task.
  static int node(const std::vector<int>& r, int i) {
    return (i < 0 || i >= static_cast<int>(r.size())) ? 0 : r[static_cast<std::size_t>(i)] + 1;
  }
  // Cost of the edge a-b for vehicle k; the "edge" depot-depot of an empty tour costs 0.
  [[nodiscard]] double link(int k, int a, int b) const {
    return (a == 0 && b == 0) ? 0.0 : d(k, a, b);
  }
  void index_route(const std::vector<int>& r);  // pos_ of r's tasks, stamped
  [[nodiscard]] bool in_route(int node) const {
    return node > 0 && stamp_[static_cast<std::size_t>(node)] == stamp_now_;
  }
  // Leximax of `times` with entries a and b (b may be -1) replaced, against sorted_.
  [[nodiscard]] bool better_with(const std::vector<double>& times, int a, double ta, int b,
                                 double tb);

  // The first kMoveCandidates entries of a node's (task's) list: the moves' candidates.
  static constexpr std::size_t kMoveCandidates = 12;
  struct Span {
    const int* first;
    const int* last;
    [[nodiscard]] const int* begin() const { return first; }
    [[nodiscard]] const int* end() const { return last; }
  };
  static Span head(const std::vector<int>& v) {
    return {v.data(), v.data() + std::min(v.size(), kMoveCandidates)};
  }
  [[nodiscard]] Span near(int node) const {
    return head(node_neighbours_[static_cast<std::size_t>(node)]);
  }
  [[nodiscard]] Span near_tasks(int task) const {
    return head(task_neighbours_[static_cast<std::size_t>(task)]);
  }

  const RoutingProblem& p_;
  std::vector<std::vector<int>> node_neighbours_;  // per node 0..n: nearest nodes (depot too)
  std::vector<std::vector<int>> task_neighbours_;  // per task: nearest tasks
  std::vector<int> pos_;                           // per node: position in the indexed route
  std::vector<unsigned> stamp_;
  unsigned stamp_now_ = 0;
  std::vector<double> sorted_, scratch_;
};

}  // namespace duet
