#pragma once
// Lower bounds that count collisions (papers/bounds.md, "Bounds that count collisions"): the
// routing relaxation's LP (lower_bounds.hpp) strengthened by conflict-clique cuts.
//
// A state of an arm is a pose or a move (model.md section 3). If every state in a set S_k of arm
// k's states conflicts with every state in a set S_l of arm l's, the two arms are never in them at
// the same time, so every plan's makespan is at least the time k spends in S_k plus the time l
// spends in S_l. A move along edge e lasts at least c_e per traversal (x_e of them), the pose at
// task i at least w_i when k serves i (y_i): the cut
//     z >= sum_{e in S_k} c_e x_k,e + sum_{i in S_k} w_i y_k,i + (the same for l)
// is linear and valid for every plan with z its makespan (waiting only lengthens the time in a
// state). Separation for a pair of arms is exact on the LP's support: a biclique of the conflict
// graph is an independent set of the bipartite compatibility graph, and a maximum weight one
// (weights c_e x*_e, w_i y*_i) is a minimum cut away (Konig). The cut found is then lifted
// greedily by every state of the two arms that conflicts with the whole other side (dense
// relations only: on-demand ones would pay a geometric test per lookup).
//
// The lead term: the cut's intervals are disjoint, both arms start and end at home, so the first
// starts after its arm has travelled there and the last ends before its arm travels back. With
// every state of the cut at least theta from home (shortest travel over the edge costs), the cut
// gains 2 theta g, where g (a pose's y, or half the cut's edges at one node) is at most 1 on
// every plan and 0 on a plan that uses no state of the cut (papers/bounds.md).
#include <optional>
#include <string>
#include <vector>

#include "model/cell_conflicts.hpp"
#include "model/instance.hpp"
#include "solvers/bounds/branch_and_cut.hpp"
#include "solvers/bounds/cut_separator.hpp"
#include "solvers/bounds/lower_bounds.hpp"

namespace duet {

class CollisionCuts final : public CutSeparator {
 public:
  // For the formulation of relaxation_of(instance) (vehicle k = arm k, node i = task i - 1).
  CollisionCuts(const Instance& instance, const CellConflicts& conflicts);
  [[nodiscard]] std::string_view name() const override { return "conflict_clique"; }
  [[nodiscard]] std::vector<OsiRowCut> separate(const RoutingFormulation& f, const double* sol,
                                                double eps, const Termination& stop) const override;

 private:
  struct Member {
    ArmState state;  // in the arm's node numbering
    int col = 0;     // x or y column
    double coef = 0.0;
    double weight = 0.0;  // coef x its LP value
    int u = 0, v = 0;     // the formulation's local nodes: the edge's ends, or the pose's twice
    double reach = 0.0;   // the least travel time from home to the state (to u or v)
  };
  [[nodiscard]] std::vector<Member> states(const RoutingFormulation& f, const double* sol, int k,
                                           bool support_only) const;
  void lift(const RoutingFormulation& f, int k, std::vector<Member>& mine,
            const std::vector<Member>& other, int l, const std::vector<double>& reach,
            double theta) const;
  // The least travel time from vehicle k's depot to each of its local nodes over the
  // formulation's edge costs (a lower bound on any sequence of moves there, and back).
  [[nodiscard]] static std::vector<double> home_distances(const RoutingFormulation& f, int k);
  [[nodiscard]] bool all_conflict(int k, ArmState s, int l, const std::vector<Member>& other) const;

  const Instance& inst_;
  const CellConflicts& cell_;
};

struct CollisionBoundResult {
  double bound = 0.0;   // the best proven: on every plan's makespan
  std::string method;   // "conflict_clique_lp" or "conflict_clique_bc"
  LpBoundResult lp;     // the LP with GSECs and conflict-clique cuts, separated to convergence
  int clique_cuts = 0;  // of lp.cuts
  std::optional<BranchCutResult> bc;  // CBC on the same formulation and cuts, when run
  double cap = 0.0;                   // the makespan cap both used
  double lp_seconds = 0.0;            // when the LP ended, from the call's start
  double seconds = 0.0;
};

// The bound of the cell's relaxation with conflict-clique cuts: its LP separated to convergence
// and then, with `branch_and_cut` and time left, CBC on the integer tours with the same cuts at
// every node (branch_and_cut.hpp). `tours` (of the relaxation of `instance`, e.g. the routing
// heuristic's) start CBC, and their summed times cap the makespan (any finite cap keeps the
// bound valid: a plan above it is above the bound too; each cut's terms are parts of the tours'
// times, so the start is a feasible point). Needs return_home (closed tours).
CollisionBoundResult collision_bound(const Instance& instance, const CellConflicts& conflicts,
                                     const RoutingSolution& tours, bool branch_and_cut,
                                     const Termination& stop = {});

}  // namespace duet
