#include "solvers/bounds/collision_cuts.hpp"

#include <CoinPackedVector.hpp>
#include <OsiRowCut.hpp>

#include <algorithm>
#include <chrono>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <utility>

#include "model/relaxation.hpp"
#include "solvers/bounds/formulation.hpp"
#include "solvers/bounds/maxflow.hpp"
#include "solvers/bounds/shortest_paths.hpp"

namespace duet {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSupport = 1e-9;  // LP values below this are not in the support
// The min cut's dense graph holds (nk + nl + 2)^2 capacities and flows: above this many support
// states a pair is not separated (no cut is ever wrong; 2 000 states take 64 MB).
constexpr int kMaxSupport = 2000;
// Lead-in thresholds tried besides 0, at quantiles of the support states' distances from home.
constexpr int kLevels = 6;
}  // namespace

CollisionCuts::CollisionCuts(const Instance& instance, const CellConflicts& conflicts)
    : inst_(instance), cell_(conflicts) {
  if (conflicts.arms() != instance.num_arms())
    throw std::logic_error("CollisionCuts: conflicts of another cell");
}

// Arm k's states with their columns: every move along an edge of the formulation, and the pose
// at each task with work > 0; with `support_only`, those of positive LP value.
std::vector<CollisionCuts::Member> CollisionCuts::states(const RoutingFormulation& f,
                                                         const double* sol, int k,
                                                         bool support_only) const {
  const std::vector<int>& nodes = f.vehicle_nodes(k);
  const ArmNodes& arm = inst_.nodes(k);
  auto arm_node = [&](int la) {
    const int problem_node = nodes[static_cast<std::size_t>(la)];
    return problem_node == 0 ? 0 : arm.node_of_task[static_cast<std::size_t>(problem_node - 1)];
  };
  const int m = static_cast<int>(nodes.size());
  std::vector<Member> out;
  for (int a = 0; a < m; ++a)
    for (int b = a + 1; b < m; ++b) {
      const int col = f.x_index(k, a, b);
      const double coef = f.edge_cost(k, a, b);
      if (coef <= 0.0 || (support_only && sol[col] <= kSupport)) continue;
      out.push_back({{arm_node(a), arm_node(b)}, col, coef, sol ? coef * sol[col] : 0.0, a, b});
    }
  for (int a = 1; a < m; ++a) {
    const double w = inst_.tasks()[static_cast<std::size_t>(nodes[static_cast<std::size_t>(a)] - 1)]
                         .work.value();
    const int col = f.y_index(k, a);
    if (w <= 0.0 || (support_only && sol[col] <= kSupport)) continue;
    const int node = arm_node(a);
    out.push_back({{node, node}, col, w, sol ? w * sol[col] : 0.0, a, a});
  }
  return out;
}

bool CollisionCuts::all_conflict(int k, ArmState s, int l, const std::vector<Member>& other) const {
  for (const Member& o : other)
    if (!cell_.conflict(k, s, l, o.state)) return false;
  return true;
}

// Adds to `mine` (arm k's side) every state of arm k at least `theta` from home (`reach`) that
// conflicts with all of `other`.
void CollisionCuts::lift(const RoutingFormulation& f, int k, std::vector<Member>& mine,
                         const std::vector<Member>& other, int l, const std::vector<double>& reach,
                         double theta) const {
  std::vector<char> in(static_cast<std::size_t>(f.num_cols()), 0);
  for (const Member& s : mine) in[static_cast<std::size_t>(s.col)] = 1;
  for (const Member& s : states(f, nullptr, k, false))
    if (!in[static_cast<std::size_t>(s.col)] && std::min(reach[s.u], reach[s.v]) >= theta &&
        all_conflict(k, s.state, l, other))
      mine.push_back(s);
}

std::vector<double> CollisionCuts::home_distances(const RoutingFormulation& f, int k) {
  return dense_shortest_paths(static_cast<int>(f.vehicle_nodes(k).size()), 0,
                              [&](int u, int v) { return f.edge_cost(k, u, v); });
}

namespace {

// The factor g of a cut's lead term, sum_j coef_j v_j: at most 1 on every plan and 0 on a plan
// that uses none of the cut's states (see separate()).
struct Indicator {
  std::vector<std::pair<int, double>> terms;  // (column, coefficient)
  double value = 0.0;                         // at the LP point
};

}  // namespace

std::vector<OsiRowCut> CollisionCuts::separate(const RoutingFormulation& f, const double* sol,
                                               double eps, const Termination& stop) const {
  // Symmetry breaking and forced vehicles keep one optimal routing solution, not every plan.
  if (f.forces_all_vehicles() || f.breaks_symmetry())
    throw std::logic_error("CollisionCuts: the formulation keeps only some solutions");
  std::vector<OsiRowCut> cuts;
  const double z = sol[f.z_col()];
  const int arms = inst_.num_arms();
  std::vector<std::vector<double>> reach(static_cast<std::size_t>(arms));
  for (int k = 0; k < arms; ++k) reach[static_cast<std::size_t>(k)] = home_distances(f, k);
  for (int k = 0; k < arms; ++k)
    for (int l = k + 1; l < arms; ++l) {
      if (stop.should_stop()) return cuts;
      if (!cell_.can_meet(k, l)) continue;
      std::vector<Member> sk = states(f, sol, k, true), sl = states(f, sol, l, true);
      for (Member& s : sk) s.reach = std::min(reach[k][s.u], reach[k][s.v]);
      for (Member& s : sl) s.reach = std::min(reach[l][s.u], reach[l][s.v]);
      // The lead-in and lead-out theta: every state of the cut at least theta from home. Tried
      // at 0 (the plain biclique) and at quantiles of the support's distances.
      std::vector<double> levels;
      for (const auto* side : {&sk, &sl})
        for (const Member& s : *side)
          if (s.reach > 0.0) levels.push_back(s.reach);
      std::sort(levels.begin(), levels.end());
      std::vector<double> thetas{0.0};
      for (int q = 1; q <= kLevels && !levels.empty(); ++q) {
        const double t = levels[(levels.size() - 1) * static_cast<std::size_t>(q) / kLevels];
        if (t > thetas.back()) thetas.push_back(t);
      }
      std::optional<OsiRowCut> plain, lead;
      double lead_violation = 0.0;
      for (double theta : thetas) {
        std::vector<Member> ck, cl;
        double total = 0.0;
        for (const Member& s : sk)
          if (s.reach >= theta) ck.push_back(s), total += s.weight;
        for (const Member& s : sl)
          if (s.reach >= theta) cl.push_back(s), total += s.weight;
        if (ck.empty() || cl.empty()) break;           // a larger theta keeps fewer still
        if (total + 2.0 * theta <= z + eps) continue;  // not even both arms' whole time
        // Source -> k's states -> (compatible pairs, uncapacitated) -> l's states -> sink: a
        // minimum cut is a minimum weight vertex cover of the compatibility graph, its
        // complement (k's states on the source side, l's on the sink side) a maximum weight
        // biclique of conflicts.
        const int nk = static_cast<int>(ck.size()), nl = static_cast<int>(cl.size());
        if (nk + nl > kMaxSupport) continue;
        const int source = nk + nl, sink = source + 1;
        DenseMaxFlow flow(nk + nl + 2);
        for (int i = 0; i < nk; ++i) flow.add_directed(source, i, ck[i].weight);
        for (int j = 0; j < nl; ++j) flow.add_directed(nk + j, sink, cl[j].weight);
        const double uncapacitated = total + 1.0;
        for (int i = 0; i < nk; ++i) {
          if (i % 64 == 0 && stop.should_stop()) return cuts;  // on demand: a test per lookup
          for (int j = 0; j < nl; ++j)
            if (!cell_.conflict(k, ck[i].state, l, cl[j].state))
              flow.add_directed(i, nk + j, uncapacitated);
        }
        flow.solve(source, sink);
        const std::vector<char>& side = flow.source_side();
        std::vector<Member> a, b;
        for (int i = 0; i < nk; ++i)
          if (side[static_cast<std::size_t>(i)]) a.push_back(ck[i]);
        for (int j = 0; j < nl; ++j)
          if (!side[static_cast<std::size_t>(nk + j)]) b.push_back(cl[j]);
        if (a.empty() || b.empty()) continue;  // one arm alone: its makespan row
        // The biclique is checked pair by pair (the cut's validity rests on it, not on the flow).
        bool biclique = true;
        for (const Member& s : a) biclique = biclique && all_conflict(k, s.state, l, b);
        if (!biclique) throw std::logic_error("CollisionCuts: the min cut gave no biclique");
        if (cell_.pair(k, l).dense()) {
          lift(f, k, a, b, l, reach[k], theta);
          lift(f, l, b, a, k, reach[l], theta);
        }
        // The lead term's g: y of a pose in the cut, or half the cut's edges at one node (at
        // most that node's y, or the vehicle's use at its depot, so at most 1); either is 0
        // unless the plan uses a state of the cut. The largest at the LP point.
        Indicator g;
        if (theta > 0.0)
          for (const auto& [arm, members] : {std::pair{k, &a}, std::pair{l, &b}}) {
            const std::size_t m = f.vehicle_nodes(arm).size();
            std::vector<Indicator> at(m);
            for (const Member& s : *members) {
              const double v = sol[s.col];
              if (s.u == s.v) {
                if (v > g.value) g = Indicator{{{s.col, 1.0}}, v};
                continue;
              }
              for (int node : {s.u, s.v}) {
                at[static_cast<std::size_t>(node)].terms.emplace_back(s.col, 0.5);
                at[static_cast<std::size_t>(node)].value += 0.5 * v;
              }
            }
            for (Indicator& c : at)
              if (c.value > g.value) g = std::move(c);
          }
        std::map<int, double> row_terms{{f.z_col(), -1.0}};
        double lhs = 0.0;  // recomputed from the LP point, not from the flow
        for (const auto* members : {&a, &b})
          for (const Member& s : *members) row_terms[s.col] += s.coef, lhs += s.coef * sol[s.col];
        for (const auto& [col, coef] : g.terms) row_terms[col] += 2.0 * theta * coef;
        lhs += 2.0 * theta * g.value;
        if (lhs <= z + eps) continue;
        CoinPackedVector row;
        for (const auto& [col, coef] : row_terms) row.insert(col, coef);
        OsiRowCut cut;
        cut.setRow(row);
        cut.setLb(-kInf);
        cut.setUb(0.0);
        cut.setGloballyValid(true);
        if (theta == 0.0) {
          plain = cut;
        } else if (lhs - z > lead_violation) {
          lead = cut, lead_violation = lhs - z;
        }
      }
      if (plain) cuts.push_back(*plain);
      if (lead) cuts.push_back(*lead);
    }
  return cuts;
}

CollisionBoundResult collision_bound(const Instance& instance, const CellConflicts& conflicts,
                                     const RoutingSolution& tours, bool branch_and_cut,
                                     const Termination& stop) {
  const auto t0 = std::chrono::steady_clock::now();
  CollisionBoundResult r;
  const RoutingProblem p = relaxation_of(instance);
  const RoutingEvaluation start = evaluate(p, tours);
  for (double t : start.vehicle_times) r.cap += t;
  r.cap = std::max(r.cap, start.makespan) * (1.0 + 1e-9) + 1e-9;
  const CollisionCuts cuts(instance, conflicts);
  LpBoundOptions o;
  o.symmetry_breaking = false;  // the cuts need every plan, not one per orbit (cells never have it)
  r.lp = lp_bound(p, r.cap, o, stop, {&cuts});
  r.clique_cuts = r.lp.extra_cuts;
  r.bound = r.lp.bound;
  r.method = "conflict_clique_lp";
  r.lp_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (branch_and_cut && !stop.should_stop()) {
    BranchCutOptions bo;
    bo.time_limit = std::max(0.0, stop.remaining_seconds());
    bo.symmetry_breaking = false;
    r.bc = duet::branch_and_cut(p, tours, bo, stop, {&cuts}, r.cap);
    if (r.bc->lower_bound > r.bound) r.bound = r.bc->lower_bound, r.method = "conflict_clique_bc";
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace duet
