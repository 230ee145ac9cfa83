// The exact branch and bound of K chains (multi_chain.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "solvers/timing/coordination.hpp"
#include "solvers/timing/multi_chain.hpp"

namespace duet {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

// The difference-constraint graph over the operations' start times: node 0 is the origin (time
// 0, fixed), node base[k] + i the start of chain k's op i. An arc (v, t, w) says x_t >= x_v + w.
//
// Horizon. Every arc leaving a node v weighs at most the duration of v's op: a chain arc weighs
// it, and an alternative "lhs <= rhs" gives the arc lhs -> rhs of weight offset(lhs) -
// offset(rhs) <= offset(lhs), which is 0 or that duration (lhs is a start or an end of v's op,
// never the origin). Without a positive cycle an earliest start is the weight of a simple path
// from the origin, whose arcs leave distinct nodes: it is at most H, the sum of all durations.
// So a label above H proves a positive cycle (an infeasible node), and H bounds every event of
// the earliest-start schedule of a feasible orientation, an optimal one included.
struct MultiChainSolver::Search {
  struct Arc {
    int to;
    double w;
  };
  struct Alt {  // x_to >= x_from + w; the right side's event is x_to + off_to
    int from = 0, to = 0;
    double w = 0.0, off_to = 0.0;
  };
  struct Disjunction {
    Alt alt[2];  // alt[0]: the first state ends before the second starts; alt[1]: the reverse
  };

  // Problem.
  int K = 0, N = 0;
  std::vector<int> base, last;   // per chain: node of op 1 minus 1; node of its last op (-1: none)
  std::vector<double> dur, rem;  // per node: its op's duration; the rest of its chain from it
  std::vector<int> next;         // per node: the next op of its chain (-1: none)
  std::vector<Disjunction> dis;
  std::vector<Alt> forced;  // alternatives whose partner is impossible
  double H = 0.0, eps_p = 0.0, eps_v = 0.0, eps_b = 0.0;

  // Search state.
  std::vector<double> x;                      // labels: the earliest starts of the current node
  std::vector<std::vector<Arc>> out;          // chosen alternatives, by tail node
  std::vector<std::pair<int, double>> trail;  // (node, label before) for backtracking
  std::vector<int> queue;
  std::vector<char> queued;
  std::vector<const Alt*> applied;  // forced alternatives added at the nodes on the path
  double lb = 0.0, best = kInf, cutoff = kInf;
  std::vector<double> best_x;
  bool impossible = false;  // some disjunction has no possible alternative
  bool have_best = false, done = false, stopped = false;
  std::uint64_t nodes = 0, node_limit = 0;
  const Termination* stop = nullptr;
  SolveStatus stop_status = SolveStatus::TimeLimit;

  void build(const MultiChainProblem& p);
  bool add_arc(const Alt& a);
  void undo(std::size_t mark);
  double makespan() const;
  void dfs();
  void record();
  // The branch and bound on q from the root bound `root` and the incumbent makespan
  // `incumbent` (+inf: none), within `limit` nodes and `halt`: fills best_x when it finds a
  // better schedule (have_best), `stopped` when a limit cut it.
  void run(const MultiChainProblem& q, double root, double incumbent, std::uint64_t limit,
           const Termination& halt);
  // The start times of best_x, chain by chain.
  [[nodiscard]] std::vector<std::vector<double>> best_starts(const MultiChainProblem& q) const;
};

void MultiChainSolver::Search::run(const MultiChainProblem& q, double root, double incumbent,
                                   std::uint64_t limit, const Termination& halt) {
  build(q);
  lb = root;
  have_best = done = stopped = false;
  nodes = 0;
  node_limit = limit;
  stop = &halt;
  best = incumbent;
  cutoff = best - eps_b;
  // The forced alternatives hold at every node; if they fail, nothing beats the incumbent (or
  // nothing is feasible).
  bool root_ok = !impossible;
  for (std::size_t f = 0; root_ok && f < forced.size(); ++f) root_ok = add_arc(forced[f]);
  if (root_ok) dfs();
}

std::vector<std::vector<double>> MultiChainSolver::Search::best_starts(
    const MultiChainProblem& q) const {
  std::vector<std::vector<double>> start(static_cast<std::size_t>(q.size()));
  for (int g = 0; g < q.size(); ++g)
    for (int i = 1; i <= q.ops(g); ++i)
      start[static_cast<std::size_t>(g)].push_back(best_x[static_cast<std::size_t>(base[g] + i)]);
  return start;
}

void MultiChainSolver::Search::build(const MultiChainProblem& p) {
  K = p.size();
  base.assign(static_cast<std::size_t>(K), 0);
  last.assign(static_cast<std::size_t>(K), -1);
  N = 1;
  for (int k = 0; k < K; ++k) {
    base[static_cast<std::size_t>(k)] = N - 1;
    N += p.ops(k);
    if (p.ops(k) > 0) last[static_cast<std::size_t>(k)] = N - 1;
  }
  const auto n = static_cast<std::size_t>(N);
  dur.assign(n, 0.0);
  rem.assign(n, 0.0);
  next.assign(n, -1);
  x.assign(n, 0.0);
  for (int k = 0; k < K; ++k) {
    const auto& d = p.chain(k);
    const int b = base[static_cast<std::size_t>(k)], nk = p.ops(k);
    double t = 0.0;
    for (int i = 1; i <= nk; ++i) {
      const auto v = static_cast<std::size_t>(b + i);
      dur[v] = d[static_cast<std::size_t>(i - 1)];
      x[v] = t;  // back to back from 0: the root's earliest starts
      t += dur[v];
      if (i < nk) next[v] = b + i + 1;
    }
    double r = 0.0;
    for (int i = nk; i >= 1; --i) {
      r += d[static_cast<std::size_t>(i - 1)];
      rem[static_cast<std::size_t>(b + i)] = r;
    }
  }
  H = p.horizon();
  // Labels are sums of durations of magnitude <= H: improvements below eps_p are rounding (a
  // zero-weight cycle must not creep upward); a disjunction counts as violated beyond eps_v,
  // which the propagation's slack never reaches; incumbents must improve by eps_b.
  const double scale = std::max(1.0, H);
  eps_p = 1e-13 * scale;
  eps_v = 1e-11 * scale;
  eps_b = 1e-12 * scale;
  dis.clear();
  forced.clear();
  impossible = false;
  for (const ChainPair& pr : p.pairs()) {
    const int ba = base[static_cast<std::size_t>(pr.k)], bb = base[static_cast<std::size_t>(pr.l)];
    auto node = [&](const TimedEvent& e) {
      switch (e.kind) {
        case TimedEvent::Kind::StartA:
          return ba + e.op;
        case TimedEvent::Kind::StartB:
          return bb + e.op;
        default:
          return 0;  // Zero (Infinite is handled by the caller)
      }
    };
    for (const TimedDisjunction& d : timed_disjunctions(pr.problem)) {
      const TimedDisjunct* side[2] = {&d.first, &d.second};
      bool possible[2], trivial = false;
      Disjunction out_d;
      for (int s = 0; s < 2; ++s) {
        possible[s] = side[s]->lhs.kind != TimedEvent::Kind::Infinite;
        if (possible[s] && side[s]->rhs.kind == TimedEvent::Kind::Infinite) trivial = true;
        if (!possible[s] || side[s]->rhs.kind == TimedEvent::Kind::Infinite) continue;
        Alt& a = out_d.alt[s];
        a.from = node(side[s]->lhs);
        a.to = node(side[s]->rhs);
        a.w = side[s]->lhs.offset - side[s]->rhs.offset;
        a.off_to = side[s]->rhs.offset;
      }
      if (trivial) continue;  // one alternative always holds
      if (!possible[0] && !possible[1]) impossible = true;
      if (possible[0] && possible[1])
        dis.push_back(out_d);
      else if (possible[0] != possible[1])
        forced.push_back(out_d.alt[possible[0] ? 0 : 1]);
    }
  }
  out.resize(n);
  for (auto& o : out) o.clear();
  queued.assign(n, 0);
  applied.clear();
  trail.clear();
  queue.clear();
}

// Adds the arc of `a` and propagates; false (labels possibly changed: undo to the mark taken
// before) when the node becomes infeasible or cannot beat the cutoff.
bool MultiChainSolver::Search::add_arc(const Alt& a) {
  out[static_cast<std::size_t>(a.from)].push_back({a.to, a.w});
  auto raise = [&](int t, double v) {
    // The origin never moves; a label that grows past H, or back at the new arc's tail, closes
    // a positive cycle (before the arc the graph had none, so any new one uses the arc, and
    // without one the tail's longest path is unchanged); a label whose chain cannot end before
    // the cutoff ends the node.
    if (t == 0 || t == a.from || v > H + eps_p) return false;
    if (v + rem[static_cast<std::size_t>(t)] >= cutoff) return false;
    trail.emplace_back(t, x[static_cast<std::size_t>(t)]);
    x[static_cast<std::size_t>(t)] = v;
    if (!queued[static_cast<std::size_t>(t)]) {
      queued[static_cast<std::size_t>(t)] = 1;
      queue.push_back(t);
    }
    return true;
  };
  auto fail = [&] {
    for (int q : queue) queued[static_cast<std::size_t>(q)] = 0;
    queue.clear();
    return false;
  };
  const double v0 = x[static_cast<std::size_t>(a.from)] + a.w;
  if (!(v0 > x[static_cast<std::size_t>(a.to)] + eps_p)) return true;
  if (a.to == 0 || v0 > H + eps_p || v0 + rem[static_cast<std::size_t>(a.to)] >= cutoff)
    return false;
  trail.emplace_back(a.to, x[static_cast<std::size_t>(a.to)]);
  x[static_cast<std::size_t>(a.to)] = v0;
  queue.push_back(a.to);
  queued[static_cast<std::size_t>(a.to)] = 1;
  // FIFO label correcting; the queue is a vector read from `head` (reset when drained).
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int v = queue[head];
    queued[static_cast<std::size_t>(v)] = 0;
    const double xv = x[static_cast<std::size_t>(v)];
    if (const int t = next[static_cast<std::size_t>(v)]; t >= 0) {
      const double nv = xv + dur[static_cast<std::size_t>(v)];
      if (nv > x[static_cast<std::size_t>(t)] + eps_p && !raise(t, nv)) return fail();
    }
    for (const Arc& arc : out[static_cast<std::size_t>(v)]) {
      const double nv = xv + arc.w;
      if (nv > x[static_cast<std::size_t>(arc.to)] + eps_p && !raise(arc.to, nv)) return fail();
    }
  }
  queue.clear();
  return true;
}

void MultiChainSolver::Search::undo(std::size_t mark) {
  while (trail.size() > mark) {
    x[static_cast<std::size_t>(trail.back().first)] = trail.back().second;
    trail.pop_back();
  }
}

double MultiChainSolver::Search::makespan() const {
  double mk = 0.0;
  for (int v : last)
    if (v >= 0)
      mk = std::max(mk, x[static_cast<std::size_t>(v)] + dur[static_cast<std::size_t>(v)]);
  return mk;
}

void MultiChainSolver::Search::record() {
  best = makespan();
  best_x = x;
  have_best = true;
  cutoff = best - eps_b;
  if (best <= lb + eps_b) done = true;  // meets the lower bound: optimal
}

void MultiChainSolver::Search::dfs() {
  if (done || stopped) return;
  if (++nodes > node_limit) {
    stopped = true;
    stop_status = SolveStatus::IterationLimit;
    return;
  }
  if ((nodes & 63) == 1 && stop && stop->should_stop()) {  // at the first node, then every 64
    stopped = true;
    stop_status = stop->status_if_stopped(SolveStatus::TimeLimit);
    return;
  }
  const std::size_t mark = trail.size(), applied_mark = applied.size();
  auto cleanup = [&] {
    undo(mark);
    while (applied.size() > applied_mark) {
      out[static_cast<std::size_t>(applied.back()->from)].pop_back();
      applied.pop_back();
    }
  };
  // The new chain end if `a` were added: a lower bound of every leaf below that keeps it.
  auto estimate = [&](const Alt& a) {
    return a.to == 0
               ? kInf
               : x[static_cast<std::size_t>(a.from)] + a.w + rem[static_cast<std::size_t>(a.to)];
  };
  const Disjunction* pick = nullptr;
  for (;;) {
    // The cutoff may have dropped since the labels were set.
    if (makespan() >= cutoff) return cleanup();
    // Every violated disjunction must be resolved below this node, by either alternative: the
    // cheaper one bounds the subtree, and an alternative that cannot beat the cutoff forces the
    // other at once (no branching). Branching is on the violated disjunction whose two states
    // overlap earliest.
    pick = nullptr;
    double pick_key = kInf;
    const std::size_t forced_from = applied.size();
    for (const Disjunction& d : dis) {
      const Alt& a0 = d.alt[0];
      const Alt& a1 = d.alt[1];
      const double r0 = x[static_cast<std::size_t>(a0.to)], r1 = x[static_cast<std::size_t>(a1.to)];
      const double l0 = x[static_cast<std::size_t>(a0.from)] + a0.w;
      const double l1 = x[static_cast<std::size_t>(a1.from)] + a1.w;
      if (l0 <= r0 + eps_v || l1 <= r1 + eps_v) continue;
      const double e0 = estimate(a0), e1 = estimate(a1);
      if (e0 >= cutoff && e1 >= cutoff) {
        applied.resize(forced_from);  // not added yet
        return cleanup();
      }
      if (e0 >= cutoff || e1 >= cutoff) {
        applied.push_back(e0 >= cutoff ? &a1 : &a0);
        continue;
      }
      const double key = std::max(r0 + a0.off_to, r1 + a1.off_to);
      if (key < pick_key) pick_key = key, pick = &d;
    }
    if (applied.size() == forced_from) break;
    for (std::size_t f = forced_from; f < applied.size(); ++f)
      if (!add_arc(*applied[f])) {
        applied.resize(f + 1);  // add_arc pushed the failed arc too
        return cleanup();
      }
  }
  if (!pick) {  // the earliest-start schedule is feasible: optimal below this node
    record();
    return cleanup();
  }
  // Both children are evaluated (propagated and undone) and the one with the shorter
  // earliest-start makespan is searched first (ties: the smaller estimate); a child that fails
  // is not searched.
  double est[2] = {estimate(pick->alt[0]), estimate(pick->alt[1])}, mk[2] = {kInf, kInf};
  for (int s = 0; s < 2; ++s) {
    if (!(est[s] < cutoff)) continue;
    const std::size_t child = trail.size();
    if (add_arc(pick->alt[s])) mk[s] = makespan();
    undo(child);
    out[static_cast<std::size_t>(pick->alt[s].from)].pop_back();
    if (!(mk[s] < kInf)) est[s] = kInf;
  }
  const int first = mk[1] < mk[0] || (mk[1] == mk[0] && est[1] < est[0]) ? 1 : 0;
  for (int s : {first, 1 - first}) {
    if (!(est[s] < cutoff)) continue;
    const std::size_t child = trail.size();
    if (add_arc(pick->alt[s])) dfs();
    undo(child);
    out[static_cast<std::size_t>(pick->alt[s].from)].pop_back();
    if (done || stopped) break;
  }
  cleanup();
}

MultiChainSolver::MultiChainSolver() : search_(std::make_unique<Search>()) {}
MultiChainSolver::~MultiChainSolver() = default;
MultiChainSolver::MultiChainSolver(MultiChainSolver&&) noexcept = default;
MultiChainSolver& MultiChainSolver::operator=(MultiChainSolver&&) noexcept = default;

namespace {

// The groups of chains linked by conflicts (connected components), each sorted, in order of
// their first chain.
std::vector<std::vector<int>> groups_of(const MultiChainProblem& p) {
  std::vector<int> root(static_cast<std::size_t>(p.size()));
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](int v) {
    while (root[static_cast<std::size_t>(v)] != v)
      v = root[static_cast<std::size_t>(v)] =
          root[static_cast<std::size_t>(root[static_cast<std::size_t>(v)])];
    return v;
  };
  for (const ChainPair& pr : p.pairs()) {
    const int a = find(pr.k), b = find(pr.l);
    root[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }
  std::vector<std::vector<int>> out;
  std::vector<int> index(static_cast<std::size_t>(p.size()), -1);
  for (int k = 0; k < p.size(); ++k) {
    const int r = find(k);
    if (index[static_cast<std::size_t>(r)] < 0) {
      index[static_cast<std::size_t>(r)] = static_cast<int>(out.size());
      out.emplace_back();
    }
    out[static_cast<std::size_t>(index[static_cast<std::size_t>(r)])].push_back(k);
  }
  return out;
}

// The chains of `group` as a problem of their own (chain g = group[g]).
MultiChainProblem sub_problem(const MultiChainProblem& p, const std::vector<int>& group) {
  std::vector<std::vector<double>> chains;
  for (int k : group) chains.push_back(p.chain(k));
  std::vector<ChainConflicts> conflicts;
  for (const ChainPair& pr : p.pairs()) {
    const auto a = std::find(group.begin(), group.end(), pr.k);
    const auto b = std::find(group.begin(), group.end(), pr.l);
    if (a == group.end() || b == group.end()) continue;
    conflicts.push_back({static_cast<int>(a - group.begin()), static_cast<int>(b - group.begin()),
                         pr.problem.conflicts()});
  }
  return MultiChainProblem(std::move(chains), std::move(conflicts));
}

}  // namespace

MultiChainSchedule MultiChainSolver::solve(const MultiChainProblem& p, const Termination& stop) {
  stats_ = {};
  const std::uint64_t node_limit = stop.iteration_limit();
  const int K = p.size();
  MultiChainSchedule result;
  result.start.assign(static_cast<std::size_t>(K), {});
  bool complete = true;  // every group has a schedule
  SolveStatus status = SolveStatus::Optimal;
  double first_makespan = 0.0, makespan = 0.0;  // max over the groups
  const auto groups = groups_of(p);
  stats_.groups = static_cast<int>(groups.size());
  CoordinationSolver coordination;
  coordination.set_termination(&stop);
  auto store = [&](const std::vector<int>& group, const std::vector<std::vector<double>>& start) {
    for (std::size_t g = 0; g < group.size(); ++g)
      result.start[static_cast<std::size_t>(group[g])] = start[g];
  };
  for (const auto& group : groups) {
    if (group.size() == 1) {  // no conflict: back to back from 0
      std::vector<double> s;
      double t = 0.0;
      for (double d : p.chain(group[0])) s.push_back(t), t += d;
      store(group, {s});
      stats_.lower_bound = std::max(stats_.lower_bound, t);
      first_makespan = std::max(first_makespan, t);
      makespan = std::max(makespan, t);
      continue;
    }
    if (group.size() == 2) {  // the coordination diagram: exact and polynomial
      const TimedEventSchedule s = coordination.solve(*p.pair(group[0], group[1]));
      if (s.status == SolveStatus::Infeasible) return MultiChainSchedule{};
      if (s.status != SolveStatus::Optimal) {
        status = s.status;
        complete = false;
        continue;
      }
      store(group, {s.start_a, s.start_b});
      stats_.lower_bound = std::max(stats_.lower_bound, s.makespan);
      first_makespan = std::max(first_makespan, s.makespan);
      makespan = std::max(makespan, s.makespan);
      continue;
    }
    std::optional<MultiChainProblem> part;
    if (group.size() < static_cast<std::size_t>(K)) part = sub_problem(p, group);
    const MultiChainProblem& q = part ? *part : p;
    // pairwise_lower_bound, under the stop condition.
    double lb = 0.0;
    for (int k = 0; k < q.size(); ++k) lb = std::max(lb, q.length(k));
    bool lb_stopped = false;
    for (const ChainPair& pr : q.pairs()) {
      lb = std::max(lb, coordination.makespan(pr.problem));
      if ((lb_stopped = coordination.stopped()) || !(lb < kInf)) break;
    }
    if (lb_stopped) {
      status = stop.status_if_stopped(SolveStatus::TimeLimit);
      complete = false;
      continue;
    }
    if (!(lb < kInf)) return MultiChainSchedule{};
    stats_.lower_bound = std::max(stats_.lower_bound, lb);
    PriorityOptions po;
    po.lower_bound = lb;
    const MultiChainSchedule first = solve_multi_chain_priority(q, po);
    first_makespan = std::max(first_makespan, first.makespan);
    if (first.status == SolveStatus::Optimal) {
      store(group, first.start);
      makespan = std::max(makespan, first.makespan);
      continue;
    }
    Search& S = *search_;
    S.run(q, lb, first.has_schedule() ? first.makespan : kInf,
          node_limit - std::min(node_limit, stats_.nodes), stop);
    stats_.nodes += S.nodes;
    if (S.have_best) {
      store(group, S.best_starts(q));
      makespan = std::max(makespan, S.best);
    } else if (first.has_schedule()) {
      store(group, first.start);
      makespan = std::max(makespan, first.makespan);
    } else if (!S.stopped) {
      return MultiChainSchedule{};  // proven infeasible
    } else {
      complete = false;
    }
    if (S.stopped) status = S.stop_status;
  }
  result.status = status;
  stats_.first_makespan = first_makespan;
  if (!complete) {
    result.start.clear();
    return result;
  }
  result.makespan = makespan;
  // Never report a schedule the definition rejects.
  if (const auto violation = check_schedule(p, result))
    throw std::logic_error("multi-chain schedule fails the timed-event check: " + *violation);
  return result;
}

MultiChainSchedule solve_multi_chain_exact(const MultiChainProblem& problem,
                                           const Termination& stop, MultiChainStats* stats) {
  MultiChainSolver solver;
  MultiChainSchedule s = solver.solve(problem, stop);
  if (stats) *stats = solver.stats();
  return s;
}

}  // namespace duet
