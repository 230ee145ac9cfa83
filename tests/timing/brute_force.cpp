#include "tests/timing/brute_force.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace duet {

namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();

struct Edge {
  int from, to;
  double w;  // x_to >= x_from + w
};

// Difference constraints over node 0 = the origin (time 0, fixed), 1..n = s_i, n+1..n+m = u_j.
class LongestPath {
 public:
  explicit LongestPath(const TimedEventProblem& p)
      : p_(p), n_(p.n()), m_(p.m()), eps_(1e-13 * std::max(1.0, p.horizon())) {
    if (n_ > 0) base_.push_back({0, 1, 0.0});
    for (int i = 1; i < n_; ++i) base_.push_back({i, i + 1, p.a(i)});
    if (m_ > 0) base_.push_back({0, n_ + 1, 0.0});
    for (int j = 1; j < m_; ++j) base_.push_back({n_ + j, n_ + j + 1, p.b(j)});
  }

  int node(const TimedEvent& e) const {
    switch (e.kind) {
      case TimedEvent::Kind::Zero:
        return 0;
      case TimedEvent::Kind::StartA:
        return e.op;
      case TimedEvent::Kind::StartB:
        return n_ + e.op;
      case TimedEvent::Kind::Infinite:
        break;
    }
    return -1;
  }
  // The edge of "lhs <= rhs"; false when the alternative is impossible (lhs = +inf), and
  // `trivial` when it always holds (rhs = +inf).
  bool edge(const TimedDisjunct& d, Edge& out, bool& trivial) const {
    trivial = false;
    if (d.lhs.kind == TimedEvent::Kind::Infinite) return false;
    if (d.rhs.kind == TimedEvent::Kind::Infinite) {
      trivial = true;
      return true;
    }
    out = {node(d.lhs), node(d.rhs), d.lhs.offset - d.rhs.offset};
    return true;
  }

  // Earliest times; false on a positive cycle or when the origin would have to move.
  bool solve(const std::vector<Edge>& extra, std::vector<double>& x) const {
    const int nodes = n_ + m_ + 1;
    x.assign(static_cast<std::size_t>(nodes), kNegInf);
    x[0] = 0.0;
    for (int pass = 0; pass <= nodes; ++pass) {
      bool changed = false;
      auto relax = [&](const Edge& e) {
        const double v = x[static_cast<std::size_t>(e.from)] + e.w;
        // Improvements below rounding are ignored: a zero-weight cycle such as
        // "u + b <= s" and "s <= u + b" must not look positive after rounding.
        if (v > x[static_cast<std::size_t>(e.to)] + eps_) {
          x[static_cast<std::size_t>(e.to)] = v;
          changed = true;
        }
      };
      for (const auto& e : base_) relax(e);
      for (const auto& e : extra) relax(e);
      if (x[0] > eps_) return false;
      if (!changed) return true;
    }
    return false;
  }

  double makespan(const std::vector<double>& x) const {
    const double ea = n_ > 0 ? x[static_cast<std::size_t>(n_)] + p_.a(n_) : 0.0;
    const double fb = m_ > 0 ? x[static_cast<std::size_t>(n_ + m_)] + p_.b(m_) : 0.0;
    return std::max(ea, fb);
  }
  double value(const TimedEvent& e, const std::vector<double>& x) const {
    if (e.kind == TimedEvent::Kind::Infinite) return std::numeric_limits<double>::infinity();
    return x[static_cast<std::size_t>(node(e))] + e.offset;
  }

  TimedEventSchedule schedule(const std::vector<double>& x) const {
    TimedEventSchedule s;
    s.status = SolveStatus::Optimal;
    s.makespan = makespan(x);
    for (int i = 1; i <= n_; ++i) s.start_a.push_back(x[static_cast<std::size_t>(i)]);
    for (int j = 1; j <= m_; ++j) s.start_b.push_back(x[static_cast<std::size_t>(n_ + j)]);
    return s;
  }

 private:
  const TimedEventProblem& p_;
  int n_, m_;
  double eps_;
  std::vector<Edge> base_;
};

}  // namespace

TimedEventSchedule enumerate_orientations(const TimedEventProblem& p, int max_conflicts) {
  const auto dis = timed_disjunctions(p);
  TimedEventSchedule best;
  best.status = SolveStatus::Infeasible;
  if (static_cast<int>(dis.size()) > max_conflicts) {
    best.status = SolveStatus::IterationLimit;  // too many conflicts to enumerate
    return best;
  }
  const LongestPath lp(p);
  const std::uint64_t count = std::uint64_t{1} << dis.size();
  std::vector<Edge> extra;
  std::vector<double> x;
  for (std::uint64_t mask = 0; mask < count; ++mask) {
    extra.clear();
    bool possible = true;
    for (std::size_t k = 0; k < dis.size() && possible; ++k) {
      const auto& d = ((mask >> k) & 1) ? dis[k].second : dis[k].first;
      Edge e{};
      bool trivial = false;
      if (!lp.edge(d, e, trivial))
        possible = false;
      else if (!trivial)
        extra.push_back(e);
    }
    if (!possible || !lp.solve(extra, x)) continue;
    const double mk = lp.makespan(x);
    if (best.status != SolveStatus::Optimal || mk < best.makespan) best = lp.schedule(x);
  }
  return best;
}

TimedEventSchedule brute_force(const TimedEventProblem& p, std::uint64_t node_limit) {
  const auto dis = timed_disjunctions(p);
  const LongestPath lp(p);
  TimedEventSchedule best;
  best.status = SolveStatus::Infeasible;
  const double eps = 1e-12 * std::max(1.0, p.horizon());
  std::vector<Edge> extra;
  std::uint64_t nodes = 0;
  bool aborted = false;
  auto holds = [&](const TimedDisjunct& d, const std::vector<double>& x) {
    return lp.value(d.lhs, x) <= lp.value(d.rhs, x) + eps;
  };
  // Depth-first; `x` is local to each level.
  auto search = [&](auto&& self) -> void {
    if (aborted) return;
    if (++nodes > node_limit) {
      aborted = true;
      return;
    }
    std::vector<double> x;
    if (!lp.solve(extra, x)) return;
    const double mk = lp.makespan(x);
    if (best.status == SolveStatus::Optimal && mk >= best.makespan) return;
    const TimedDisjunction* violated = nullptr;
    for (const auto& d : dis)
      if (!holds(d.first, x) && !holds(d.second, x)) {
        violated = &d;
        break;
      }
    if (!violated) {
      best = lp.schedule(x);
      return;
    }
    for (const TimedDisjunct* alt : {&violated->first, &violated->second}) {
      Edge e{};
      bool trivial = false;
      if (!lp.edge(*alt, e, trivial) || trivial) continue;  // trivial cannot be violated
      extra.push_back(e);
      self(self);
      extra.pop_back();
    }
  };
  search(search);
  if (aborted)
    best = TimedEventSchedule{
        SolveStatus::IterationLimit, std::numeric_limits<double>::infinity(), {}, {}};
  return best;
}

}  // namespace duet
