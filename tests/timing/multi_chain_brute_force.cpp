#include "tests/timing/multi_chain_brute_force.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace duet {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// An event: x[var] + off, var 0 = the origin (time 0); or +infinity (a start past the last op).
struct Event {
  int var = 0;
  double off = 0.0;
  bool infinite = false;
};

struct Constraint {
  int from, to;
  double w;  // x[to] >= x[from] + w
};

// "q <= p'" for the end q of one state and the start p' of the other.
struct Order {
  Event before_end, after_start;
};

struct Conflict {
  Order one, other;  // X before Y, Y before X
};

class Reference {
 public:
  explicit Reference(const MultiChainProblem& p) : p_(p), scale_(std::max(1.0, p.horizon())) {
    int v = 1;
    for (int k = 0; k < p.size(); ++k) {
      first_.push_back(v);
      v += p.ops(k);
    }
    vars_ = v;
    for (const ChainPair& pr : p.pairs()) {
      const auto& c = pr.problem.conflicts();
      for (const auto& x : c.op_op) add(op(pr.k, x.i), op(pr.l, x.j));
      for (const auto& x : c.point_op) add(point(pr.k, x.i), op(pr.l, x.j));
      for (const auto& x : c.op_point) add(op(pr.k, x.i), point(pr.l, x.j));
      for (const auto& x : c.point_point) add(point(pr.k, x.i), point(pr.l, x.j));
    }
  }

  const std::vector<Conflict>& conflicts() const { return conflicts_; }

  // The constraint of "end <= start"; false when the end is +infinity (never holds).
  bool constraint(const Order& o, Constraint& out) const {
    if (o.before_end.infinite) return false;
    out = {o.before_end.var, o.after_start.var, o.before_end.off - o.after_start.off};
    return true;
  }

  // Earliest times under the chains and `extra`; false when infeasible.
  bool earliest(const std::vector<Constraint>& extra, std::vector<double>& x) const {
    x.assign(static_cast<std::size_t>(vars_), -kInfinity);
    x[0] = 0.0;
    const double eps = 1e-12 * scale_;
    for (int pass = 0; pass <= vars_; ++pass) {
      bool changed = false;
      auto relax = [&](int from, int to, double w) {
        const double v = x[static_cast<std::size_t>(from)] + w;
        if (v > x[static_cast<std::size_t>(to)] + eps) {
          x[static_cast<std::size_t>(to)] = v;
          changed = true;
        }
      };
      for (int k = 0; k < p_.size(); ++k) {
        const int f = first_[static_cast<std::size_t>(k)];
        if (p_.ops(k) > 0) relax(0, f, 0.0);
        for (int i = 1; i < p_.ops(k); ++i)
          relax(f + i - 1, f + i, p_.chain(k)[static_cast<std::size_t>(i - 1)]);
      }
      for (const Constraint& c : extra) relax(c.from, c.to, c.w);
      if (x[0] > eps) return false;  // the origin would have to move
      if (!changed) return true;
    }
    return false;  // still changing after |V| passes: a positive cycle
  }

  double value(const Event& e, const std::vector<double>& x) const {
    return e.infinite ? kInfinity : x[static_cast<std::size_t>(e.var)] + e.off;
  }
  bool holds(const Order& o, const std::vector<double>& x) const {
    return !o.before_end.infinite &&
           value(o.before_end, x) <= value(o.after_start, x) + 1e-10 * scale_;
  }

  double makespan(const std::vector<double>& x) const {
    double mk = 0.0;
    for (int k = 0; k < p_.size(); ++k)
      if (p_.ops(k) > 0) {
        const int last = first_[static_cast<std::size_t>(k)] + p_.ops(k) - 1;
        mk = std::max(mk, x[static_cast<std::size_t>(last)] + p_.chain(k).back());
      }
    return mk;
  }

  MultiChainSchedule schedule(const std::vector<double>& x) const {
    MultiChainSchedule s;
    s.status = SolveStatus::Optimal;
    s.makespan = makespan(x);
    for (int k = 0; k < p_.size(); ++k) {
      s.start.emplace_back();
      for (int i = 0; i < p_.ops(k); ++i)
        s.start.back().push_back(
            x[static_cast<std::size_t>(first_[static_cast<std::size_t>(k)] + i)]);
    }
    return s;
  }

 private:
  struct State {
    Event start, end;
  };
  // Op i of chain k: [s_i, s_i + d_i].
  State op(int k, int i) const {
    const int v = first_[static_cast<std::size_t>(k)] + i - 1;
    return {{v, 0.0, false}, {v, p_.chain(k)[static_cast<std::size_t>(i - 1)], false}};
  }
  // Point i of chain k: [end of op i (0 for i = 0), start of op i+1 (+inf after the last)].
  State point(int k, int i) const {
    const int f = first_[static_cast<std::size_t>(k)];
    const Event from = i == 0
                           ? Event{0, 0.0, false}
                           : Event{f + i - 1, p_.chain(k)[static_cast<std::size_t>(i - 1)], false};
    const Event to = i == p_.ops(k) ? Event{0, 0.0, true} : Event{f + i, 0.0, false};
    return {from, to};
  }
  void add(const State& x, const State& y) {
    conflicts_.push_back({{x.end, y.start}, {y.end, x.start}});
  }

  const MultiChainProblem& p_;
  double scale_;
  std::vector<int> first_;  // per chain: the variable of its op 1
  int vars_ = 1;
  std::vector<Conflict> conflicts_;
};

}  // namespace

MultiChainSchedule enumerate_multi_chain(const MultiChainProblem& p, int max_conflicts) {
  const Reference ref(p);
  const auto& cs = ref.conflicts();
  MultiChainSchedule best;
  if (static_cast<int>(cs.size()) > max_conflicts) {
    best.status = SolveStatus::IterationLimit;
    return best;
  }
  std::vector<Constraint> extra;
  std::vector<double> x;
  for (std::uint64_t mask = 0; mask < (std::uint64_t{1} << cs.size()); ++mask) {
    extra.clear();
    bool possible = true;
    for (std::size_t q = 0; q < cs.size() && possible; ++q) {
      Constraint c{};
      possible = ref.constraint((mask >> q) & 1 ? cs[q].other : cs[q].one, c);
      extra.push_back(c);
    }
    if (!possible || !ref.earliest(extra, x)) continue;
    const double mk = ref.makespan(x);
    if (best.status != SolveStatus::Optimal || mk < best.makespan) best = ref.schedule(x);
  }
  return best;
}

MultiChainSchedule brute_force_multi_chain(const MultiChainProblem& p, std::uint64_t node_limit) {
  const Reference ref(p);
  const auto& cs = ref.conflicts();
  MultiChainSchedule best;
  std::vector<Constraint> extra;
  std::uint64_t nodes = 0;
  bool aborted = false;
  auto search = [&](auto&& self) -> void {
    if (aborted) return;
    if (++nodes > node_limit) {
      aborted = true;
      return;
    }
    std::vector<double> x;
    if (!ref.earliest(extra, x)) return;
    const double mk = ref.makespan(x);
    if (best.status == SolveStatus::Optimal && mk >= best.makespan) return;
    const Conflict* violated = nullptr;
    for (const Conflict& c : cs)
      if (!ref.holds(c.one, x) && !ref.holds(c.other, x)) {
        violated = &c;
        break;
      }
    if (!violated) {
      best = ref.schedule(x);
      return;
    }
    for (const Order* o : {&violated->one, &violated->other}) {
      Constraint c{};
      if (!ref.constraint(*o, c)) continue;
      extra.push_back(c);
      self(self);
      extra.pop_back();
    }
  };
  search(search);
  if (aborted) {
    best = MultiChainSchedule{};
    best.status = SolveStatus::IterationLimit;
  }
  return best;
}

}  // namespace duet
