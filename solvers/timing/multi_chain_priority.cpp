// The pairwise lower bound and the priority timing of K chains (multi_chain.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/rng.hpp"
#include "solvers/timing/coordination.hpp"
#include "solvers/timing/multi_chain.hpp"

namespace duet {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Interval {
  double lo, hi;  // closed [lo, hi]; hi may be +inf
};
using Set = std::vector<Interval>;  // sorted, disjoint

// [0, inf) minus the union of the open intervals (lo, hi) in `open` (which gets sorted).
void complement(std::vector<Interval>& open, Set& out) {
  out.clear();
  std::sort(open.begin(), open.end(),
            [](const Interval& x, const Interval& y) { return x.lo < y.lo; });
  double from = 0.0;  // the first point not excluded so far
  for (const Interval& o : open) {
    if (!(o.lo < o.hi) || o.hi <= from) continue;   // empty, or wholly before `from`
    if (o.lo >= from) out.push_back({from, o.lo});  // both ends are allowed: the hole is open
    from = o.hi;
    if (!(from < kInf)) return;
  }
  out.push_back({from, kInf});
}

void intersect(const Set& a, const Set& b, Set& out) {
  out.clear();
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const double lo = std::max(a[i].lo, b[j].lo), hi = std::min(a[i].hi, b[j].hi);
    if (lo <= hi) out.push_back({lo, hi});
    if (a[i].hi < b[j].hi)
      ++i;
    else
      ++j;
  }
}

// A fixed state (of a chain timed earlier) in conflict with a state of the chain being timed.
using Fixed = std::vector<Interval>;  // [r, w] each

// The latest departure from a point reached at e: the first conflicting state that starts at or
// after e (and is not an instant at e, which touches only), +inf when none.
double latest_departure(const Fixed& f, double e) {
  double l = kInf;
  for (const Interval& x : f)
    if (x.lo >= e && x.hi > e) l = std::min(l, x.lo);
  return l;
}

// Times one chain against fixed chains, exactly (multi_chain.hpp); buffers are kept.
class ChainTimer {
 public:
  // Chain c against every chain k with fixed[k] (start[k] holds its start times); on success
  // writes start[c] and returns true. `late`: rebuild the start times with the latest arrivals
  // at the points (the chain waits early, at its first points), otherwise the earliest.
  bool time(const MultiChainProblem& p, int c, const std::vector<char>& fixed,
            std::vector<std::vector<double>>& start, bool late) {
    const int n = p.ops(c);
    const auto& d = p.chain(c);
    collect(p, c, fixed, start);
    R_.resize(static_cast<std::size_t>(n + 1));
    R_[0].assign(1, {0.0, 0.0});
    for (int i = 0; i < n; ++i) {
      // Departure windows from point i, then the feasible starts of op i+1.
      const Fixed& pf = pt_[static_cast<std::size_t>(i)];
      windows_.clear();
      for (const Interval& r : R_[static_cast<std::size_t>(i)]) {
        const double hi = std::max(r.hi, latest_departure(pf, r.hi));
        if (!windows_.empty() && r.lo <= windows_.back().hi)
          windows_.back().hi = std::max(windows_.back().hi, hi);
        else
          windows_.push_back({r.lo, hi});
      }
      const double di = d[static_cast<std::size_t>(i)];
      holes_.clear();
      for (const Interval& x : op_[static_cast<std::size_t>(i + 1)])
        holes_.push_back({x.lo - di, x.hi});
      complement(holes_, allowed_);
      intersect(windows_, allowed_, starts_);
      // Arrivals at point i+1.
      for (Interval& s : starts_) s.lo += di, s.hi += di;
      holes_.assign(pt_[static_cast<std::size_t>(i + 1)].begin(),
                    pt_[static_cast<std::size_t>(i + 1)].end());
      complement(holes_, allowed_);
      intersect(starts_, allowed_, R_[static_cast<std::size_t>(i + 1)]);
      if (R_[static_cast<std::size_t>(i + 1)].empty()) return false;
    }
    // The last point is held forever: arrive after every conflicting fixed state has ended.
    double stay = 0.0;
    for (const Interval& x : pt_[static_cast<std::size_t>(n)]) stay = std::max(stay, x.hi);
    if (!(stay < kInf)) return false;
    double e = kInf;
    for (const Interval& r : R_[static_cast<std::size_t>(n)])
      if (r.hi >= stay) {
        e = std::max(r.lo, stay);
        break;
      }
    if (!(e < kInf)) return false;
    // Backwards: op i starts at e_i - d_i, and an arrival at point i-1 is chosen from which
    // that start can be reached (waiting there).
    auto& st = start[static_cast<std::size_t>(c)];
    st.assign(static_cast<std::size_t>(n), 0.0);
    const double tol = 1e-12 * std::max(1.0, p.horizon());
    for (int i = n; i >= 1; --i) {
      const double s = std::max(0.0, e - d[static_cast<std::size_t>(i - 1)]);
      st[static_cast<std::size_t>(i - 1)] = s;
      if (i > 1)
        e = arrival(R_[static_cast<std::size_t>(i - 1)], pt_[static_cast<std::size_t>(i - 1)], s,
                    late, tol);
    }
    return true;
  }

 private:
  // An arrival e at a point, from its arrival set R and conflicting states f, with
  // e <= s <= latest_departure(e): the latest such e or the earliest. The start s was computed
  // as a later arrival minus a duration, so it may miss its interval by a rounding error `tol`:
  // the interval that fits best is taken, and e is clamped into it.
  static double arrival(const Set& R, const Fixed& f, double s, bool late, double tol) {
    double best = R.front().lo, best_miss = kInf;
    for (const Interval& r : R) {
      if (r.lo > s + tol) break;
      double e = std::clamp(s, r.lo, r.hi);
      if (!late) {
        // Earliest: from the interval's start, skip past every conflicting state that would
        // end the wait before s (a state [x, w] with e <= x < s and w > e forces e >= w).
        double early = r.lo;
        for (bool moved = true; moved;) {
          moved = false;
          for (const Interval& x : f)
            if (x.lo >= early && x.lo < s - tol && x.hi > early) early = x.hi, moved = true;
        }
        if (early <= e) e = early;
      }
      const double miss = std::max(0.0, e - s) + std::max(0.0, s - latest_departure(f, e));
      if (miss <= tol) {
        if (!late) return e;        // the first fitting interval has the earliest arrival
        best = e, best_miss = 0.0;  // a later fitting interval arrives later: keep looking
      } else if (best_miss > tol && miss < best_miss) {
        best = e, best_miss = miss;
      }
    }
    return best;
  }

  // The fixed states that conflict with each op (op_[1..n]) and point (pt_[0..n]) of chain c.
  void collect(const MultiChainProblem& p, int c, const std::vector<char>& fixed,
               const std::vector<std::vector<double>>& start) {
    const int n = p.ops(c);
    op_.resize(static_cast<std::size_t>(n + 1));
    pt_.resize(static_cast<std::size_t>(n + 1));
    for (auto& f : op_) f.clear();
    for (auto& f : pt_) f.clear();
    for (const ChainPair& pr : p.pairs()) {
      if (pr.k != c && pr.l != c) continue;
      const int other = pr.k == c ? pr.l : pr.k;
      if (!fixed[static_cast<std::size_t>(other)]) continue;
      const bool we_are_a = pr.k == c;
      const auto& so = start[static_cast<std::size_t>(other)];
      const auto& dur = p.chain(other);
      const int no = p.ops(other);
      auto op_of = [&](int j) {  // the other chain's op j
        const double s = so[static_cast<std::size_t>(j - 1)];
        return Interval{s, s + dur[static_cast<std::size_t>(j - 1)]};
      };
      auto point_of = [&](int j) {  // the other chain's point j
        const double lo =
            j == 0 ? 0.0
                   : so[static_cast<std::size_t>(j - 1)] + dur[static_cast<std::size_t>(j - 1)];
        return Interval{lo, j == no ? kInf : so[static_cast<std::size_t>(j)]};
      };
      const auto& cf = pr.problem.conflicts();
      // (ours, theirs) for each kind, with A = pr.k and B = pr.l.
      for (const auto& x : cf.op_op)
        we_are_a ? op_[static_cast<std::size_t>(x.i)].push_back(op_of(x.j))
                 : op_[static_cast<std::size_t>(x.j)].push_back(op_of(x.i));
      for (const auto& x : cf.point_op)
        we_are_a ? pt_[static_cast<std::size_t>(x.i)].push_back(op_of(x.j))
                 : op_[static_cast<std::size_t>(x.j)].push_back(point_of(x.i));
      for (const auto& x : cf.op_point)
        we_are_a ? op_[static_cast<std::size_t>(x.i)].push_back(point_of(x.j))
                 : pt_[static_cast<std::size_t>(x.j)].push_back(op_of(x.i));
      for (const auto& x : cf.point_point)
        we_are_a ? pt_[static_cast<std::size_t>(x.i)].push_back(point_of(x.j))
                 : pt_[static_cast<std::size_t>(x.j)].push_back(point_of(x.i));
    }
  }

  std::vector<Fixed> op_, pt_;
  std::vector<Set> R_;  // arrival sets per point
  Set windows_, allowed_, starts_;
  std::vector<Interval> holes_;
};

double makespan_of(const MultiChainProblem& p, const std::vector<std::vector<double>>& start) {
  double mk = 0.0;
  for (int k = 0; k < p.size(); ++k)
    if (p.ops(k) > 0)
      mk = std::max(mk, start[static_cast<std::size_t>(k)].back() + p.chain(k).back());
  return mk;
}

bool time_order(const MultiChainProblem& p, const std::vector<int>& order, bool late,
                ChainTimer& timer, std::vector<char>& fixed,
                std::vector<std::vector<double>>& start) {
  fixed.assign(static_cast<std::size_t>(p.size()), 0);
  start.assign(static_cast<std::size_t>(p.size()), {});
  for (int c : order) {
    if (!timer.time(p, c, fixed, start, late)) return false;
    fixed[static_cast<std::size_t>(c)] = 1;
  }
  return true;
}

// The orders to try (multi_chain.hpp, PriorityOptions::max_orders).
std::vector<std::vector<int>> orders_to_try(const MultiChainProblem& p, int max_orders) {
  const int K = p.size();
  std::vector<std::vector<int>> out;
  auto add = [&](const std::vector<int>& o) {
    if (std::find(out.begin(), out.end(), o) == out.end()) out.push_back(o);
  };
  std::vector<int> id(static_cast<std::size_t>(K));
  std::iota(id.begin(), id.end(), 0);
  std::vector<double> length(static_cast<std::size_t>(K));
  std::vector<std::size_t> count(static_cast<std::size_t>(K), 0);
  for (int k = 0; k < K; ++k) length[static_cast<std::size_t>(k)] = p.length(k);
  for (const ChainPair& pr : p.pairs()) {
    count[static_cast<std::size_t>(pr.k)] += pr.problem.conflicts().size();
    count[static_cast<std::size_t>(pr.l)] += pr.problem.conflicts().size();
  }
  auto sorted = [&](auto key) {
    std::vector<int> o = id;
    std::stable_sort(o.begin(), o.end(), [&](int x, int y) { return key(x) < key(y); });
    return o;
  };
  const auto L = [&](int k) { return length[static_cast<std::size_t>(k)]; };
  const auto C = [&](int k) { return static_cast<double>(count[static_cast<std::size_t>(k)]); };
  add(id);
  add(std::vector<int>(id.rbegin(), id.rend()));
  add(sorted([&](int k) { return -L(k); }));
  add(sorted([&](int k) { return L(k); }));
  add(sorted([&](int k) { return -C(k); }));
  add(sorted([&](int k) { return C(k); }));
  const std::size_t limit =
      max_orders > 0 ? static_cast<std::size_t>(max_orders) : (K <= 4 ? 24 : out.size());
  if (K <= 4 || out.size() < limit) {
    if (K <= 8) {  // further permutations in lexicographic order (8! = 40 320)
      std::vector<int> o = id;
      do add(o);
      while (out.size() < limit && std::next_permutation(o.begin(), o.end()));
    } else {
      Rng rng(20240615);
      for (int tries = 0; out.size() < limit && tries < 100 * max_orders; ++tries) {
        std::vector<int> o = id;
        rng.shuffle(o.begin(), o.end());
        add(o);
      }
    }
  }
  if (out.size() > limit) out.resize(limit);
  return out;
}

}  // namespace

double pairwise_lower_bound(const MultiChainProblem& p) {
  double lb = 0.0;
  for (int k = 0; k < p.size(); ++k) lb = std::max(lb, p.length(k));
  CoordinationSolver solver;
  for (const ChainPair& pr : p.pairs()) {
    const double mk = solver.makespan(pr.problem);
    if (!(mk < kInf)) return kInf;
    lb = std::max(lb, mk);
  }
  return lb;
}

MultiChainSchedule solve_multi_chain_order(const MultiChainProblem& p,
                                           const std::vector<int>& order) {
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> id(static_cast<std::size_t>(p.size()));
  std::iota(id.begin(), id.end(), 0);
  if (sorted != id) throw std::invalid_argument("solve_multi_chain_order: not a permutation");
  ChainTimer timer;
  std::vector<char> fixed;
  MultiChainSchedule out;
  if (!time_order(p, order, true, timer, fixed, out.start)) {
    out.start.clear();
    return out;
  }
  out.status = SolveStatus::Feasible;
  out.makespan = makespan_of(p, out.start);
  return out;
}

MultiChainSchedule solve_multi_chain_priority(const MultiChainProblem& p,
                                              const PriorityOptions& options) {
  ChainTimer timer;
  std::vector<char> fixed;
  std::vector<std::vector<double>> start;
  MultiChainSchedule best;
  const double lb = std::isnan(options.lower_bound) ? pairwise_lower_bound(p) : options.lower_bound;
  if (!(lb < kInf)) return best;  // some pair is infeasible: no order can work
  const double tie = 1e-9 * std::max(1.0, lb);
  for (const auto& order : orders_to_try(p, options.max_orders)) {
    for (bool late : {true, false}) {
      // The later chains see different fixed schedules in the two variants.
      if (!time_order(p, order, late, timer, fixed, start)) continue;
      const double mk = makespan_of(p, start);
      if (!best.has_schedule() || mk < best.makespan) {
        best.status = SolveStatus::Feasible;
        best.makespan = mk;
        best.start = start;
      }
    }
    if (best.has_schedule() && best.makespan <= lb + tie) break;  // cannot be beaten
  }
  if (!best.has_schedule()) return best;
  if (best.makespan <= lb + tie) best.status = SolveStatus::Optimal;
  if (const auto violation = check_schedule(p, best))
    throw std::logic_error("priority timing fails the timed-event check: " + *violation);
  return best;
}

}  // namespace duet
