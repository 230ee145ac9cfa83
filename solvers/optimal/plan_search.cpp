#include "solvers/optimal/plan_search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "model/problem_builder.hpp"
#include "solvers/timing/multi_chain.hpp"

namespace duet {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kInf = std::numeric_limits<double>::infinity();

// How far the arm's travel times fall short of the triangle inequality (0 in exact arithmetic,
// model.md section 2; a rounding error in floating point): t(u, w) <= t(u, v) + t(v, w) + slack.
// The bounds below use the inequality only with this slack, once per task a path may still visit.
// O(n^3): when `stop` fires first (a large cell), the arm's longest travel time, which every
// triple satisfies (the bounds get weaker, not wrong).
double metric_slack(const ArmNodes& nodes, const Termination& stop) {
  double slack = 0.0, longest = 0.0;
  const int n = nodes.size();
  for (int u = 0; u < n; ++u)
    for (int v = 0; v < n; ++v) longest = std::max(longest, nodes.travel_time(u, v).value());
  for (int u = 0; u < n; ++u) {
    if (stop.should_stop()) return longest;
    for (int v = 0; v < n; ++v)
      for (int w = 0; w < n; ++w)
        slack = std::max(slack, nodes.travel_time(u, w).value() - nodes.travel_time(u, v).value() -
                                    nodes.travel_time(v, w).value());
  }
  return slack;
}

// One arm's part of a node: a prefix of its sequence.
struct Prefix {
  std::vector<int> tasks;
  int last = 0;         // node of the last task (0 = home when empty)
  double busy = 0.0;    // its moves and works, without the way home
  bool closed = false;  // takes no more tasks
};

class Search {
 public:
  Search(const Instance& instance, const CellConflicts& conflicts, const Termination& stop)
      : inst_(instance),
        cell_(conflicts),
        stop_(stop),
        // The timings inside a node poll the time and signals only: the iteration limit counts
        // this search's nodes, not theirs.
        inner_stop_([stop] { return stop.reason(); }),
        arms_(instance.num_arms()),
        prefix_(static_cast<std::size_t>(arms_)),
        assigned_(static_cast<std::size_t>(instance.num_tasks()), 0),
        remaining_(instance.num_tasks()) {
    for (int k = 0; k < arms_; ++k) slack_.push_back(metric_slack(instance.nodes(k), stop));
  }

  PlanSearchResult run(const std::vector<Plan>& starts) {
    const auto t0 = Clock::now();
    res_.root_bound = bound();
    open_lb_ = res_.root_bound;
    for (const Plan& p : starts) {
      if (poll()) break;
      offer(p, res_.root_bound);
    }
    if (!stopped_) {
      open_lb_ = kInf;
      if (res_.root_bound < cutoff()) explore(res_.root_bound);
    }
    res_.nodes = nodes_;
    res_.upper = best_;
    if (!stopped_) {
      res_.status = std::isfinite(best_) ? SolveStatus::Optimal : SolveStatus::Infeasible;
      res_.lower = std::isfinite(best_) ? best_ - tolerance() : kInf;
    } else {
      res_.status = nodes_ >= stop_.iteration_limit()
                        ? SolveStatus::IterationLimit
                        : stop_.status_if_stopped(SolveStatus::TimeLimit);
      res_.lower = std::min(open_lb_, best_);
    }
    res_.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return std::move(res_);
  }

 private:
  [[nodiscard]] double tolerance() const {
    return kPlanSearchTolerance * std::max(1.0, std::isfinite(best_) ? best_ : 1.0);
  }
  // Nodes whose bound reaches this cannot hold a better plan.
  [[nodiscard]] double cutoff() const { return best_ - tolerance(); }

  bool poll() {
    if (stopped_) return true;
    if (nodes_ >= stop_.iteration_limit() || (nodes_ % 64 == 0 && stop_.should_stop()))
      stopped_ = true;
    return stopped_;
  }

  [[nodiscard]] Plan plan() const {
    Plan p(arms_);
    for (int k = 0; k < arms_; ++k) p.tasks[k] = prefix_[k].tasks;
    return p;
  }

  // Times a complete plan exactly and keeps it when it is the best so far.
  void offer(const Plan& plan, double node_bound) {
    ++res_.leaves;
    MultiChainSchedule t = solver_.solve(multi_chain_problem(inst_, cell_, plan), inner_stop_);
    if (t.status != SolveStatus::Optimal && t.status != SolveStatus::Infeasible) {
      stopped_ = true;  // cut short: the plan's own timing is not proven, its subtree stays open
      open_lb_ = std::min(open_lb_, node_bound);
    }
    if (t.has_schedule() && t.makespan < best_) {
      best_ = t.makespan;
      res_.plan = plan;
      res_.timing = std::move(t);
    }
  }

  [[nodiscard]] int last_node(int k, int task) const { return inst_.nodes(k).node_of_task[task]; }
  [[nodiscard]] double leg(int k, int from, int to) const {
    return inst_.nodes(k).travel_time(from, to).value();
  }
  [[nodiscard]] double work(int task) const { return inst_.tasks()[task].work.value(); }
  [[nodiscard]] double way_home(int k) const {
    const Prefix& p = prefix_[k];
    return inst_.return_home() && !p.tasks.empty() ? leg(k, p.last, 0) : 0.0;
  }
  // May arm k still take a task? (Open, and some unassigned task is one it serves.)
  [[nodiscard]] bool takes_more(int k) const {
    if (prefix_[k].closed) return false;
    for (int t = 0; t < inst_.num_tasks(); ++t)
      if (!assigned_[t] && inst_.serves(k, t)) return true;
    return false;
  }

  // The larger of the two bounds of the current node (+infinity: no completion).
  double bound() {
    ++nodes_;
    poll();
    std::vector<char> open(static_cast<std::size_t>(arms_));
    for (int k = 0; k < arms_; ++k) open[k] = takes_more(k);
    const double a = assignment_bound(open);
    if (!(a < cutoff())) return a;
    return std::max(a, timing_bound(open));
  }

  // Each arm's time is at least its prefix plus its way home; giving it unassigned task t adds
  // at least leg(last, t) + w_t + leg(t, home) - leg(last, home) (the triangle inequality, with
  // the slack once per task it may still take); every unassigned task goes to an open arm that
  // serves it, and the open arms share all the unassigned work.
  [[nodiscard]] double assignment_bound(const std::vector<char>& open) const {
    double lb = 0.0, open_sum = 0.0;
    int open_count = 0;
    std::vector<int> may(static_cast<std::size_t>(arms_), 0);
    for (int t = 0; t < inst_.num_tasks(); ++t)
      if (!assigned_[t])
        for (int k = 0; k < arms_; ++k) may[k] += open[k] && inst_.serves(k, t);
    for (int k = 0; k < arms_; ++k) {
      const double base = prefix_[k].busy + way_home(k) - may[k] * slack_[k];
      lb = std::max(lb, base);
      if (open[k]) open_sum += base, ++open_count;
    }
    double unassigned_work = 0.0;
    for (int t = 0; t < inst_.num_tasks(); ++t) {
      if (assigned_[t]) continue;
      unassigned_work += work(t);
      double best = kInf;
      for (int k = 0; k < arms_; ++k) {
        if (!open[k] || !inst_.serves(k, t)) continue;
        const Prefix& p = prefix_[k];
        const int node = last_node(k, t);
        const double home = inst_.return_home() ? leg(k, node, 0) : 0.0;
        best = std::min(best, p.busy + leg(k, p.last, node) + work(t) + home - may[k] * slack_[k]);
      }
      lb = std::max(lb, best);  // +infinity when no open arm serves t
    }
    if (open_count > 0) lb = std::max(lb, (open_sum + unassigned_work) / open_count);
    return lb;
  }

  // The least duration of what an open arm still does after leaving its last task: its way home
  // and, for each unassigned task no other open arm serves, the way through it.
  [[nodiscard]] double tail(int k, const std::vector<char>& open) const {
    const Prefix& p = prefix_[k];
    double least = way_home(k);
    int may = 0;
    double forced_work = 0.0;
    for (int t = 0; t < inst_.num_tasks(); ++t) {
      if (assigned_[t] || !inst_.serves(k, t)) continue;
      ++may;
      bool other = false;
      for (int l = 0; l < arms_ && !other; ++l) other = l != k && open[l] && inst_.serves(l, t);
      if (other) continue;
      const int node = last_node(k, t);
      forced_work += work(t);
      least = std::max(
          least, leg(k, p.last, node) + work(t) + (inst_.return_home() ? leg(k, node, 0) : 0.0));
    }
    return std::max(0.0, std::max(least, forced_work) - may * slack_[k]);
  }

  // The exact timing of the prefixes: closed arms with their whole chain, open ones with their
  // prefix and then one operation of length tail() that conflicts with nothing (nor does the
  // point after it). Every schedule of a completion gives a schedule of this problem that ends
  // no later, so its optimum bounds the completions (papers/bounds.md).
  double timing_bound(const std::vector<char>& open) {
    std::vector<std::vector<double>> chains(static_cast<std::size_t>(arms_));
    std::vector<std::vector<ArmState>> ops(static_cast<std::size_t>(arms_)),
        points(static_cast<std::size_t>(arms_));
    for (int k = 0; k < arms_; ++k) {
      std::vector<Operation> chain = operation_chain(inst_, k, prefix_[k].tasks);
      if (open[k] && inst_.return_home() && !prefix_[k].tasks.empty()) chain.pop_back();
      ops[k].push_back({0, 0});  // unused: operations count from 1
      points[k].push_back({0, 0});
      for (const Operation& op : chain) {
        chains[k].push_back(op.end - op.start);
        ops[k].push_back(op.state());
        points[k].push_back({op.to, op.to});
      }
      if (open[k]) chains[k].push_back(tail(k, open));
    }
    std::vector<ChainConflicts> conflicts;
    for (int a = 0; a < arms_; ++a)
      for (int b = a + 1; b < arms_; ++b)
        if (cell_.can_meet(a, b)) conflicts.push_back(pair_conflicts(a, b, ops, points));
    MultiChainSchedule t =
        solver_.solve(MultiChainProblem(std::move(chains), std::move(conflicts)), inner_stop_);
    if (remaining_ == 0) {
      // A complete plan: no arm is open, so this is the plan's own timed-event problem and its
      // optimum the plan's makespan (the leaf is not timed again).
      ++res_.leaves;
      if (t.has_schedule() && t.makespan < best_) {
        best_ = t.makespan;
        res_.plan = plan();
        res_.timing = t;
      }
    }
    if (t.status == SolveStatus::Optimal) return t.makespan;
    if (t.status == SolveStatus::Infeasible) return kInf;
    stopped_ = true;
    return solver_.stats().lower_bound;
  }

  // The conflicts of arms a < b in the truncated chains: an open arm's last operation and point
  // (the free tail) take part in none.
  ChainConflicts pair_conflicts(int a, int b, const std::vector<std::vector<ArmState>>& ops,
                                const std::vector<std::vector<ArmState>>& points) const {
    ChainConflicts c{a, b, {}};
    const int n = static_cast<int>(ops[a].size()) - 1, m = static_cast<int>(ops[b].size()) - 1;
    // ops and points hold the real states only: an open arm's tail (operation n + 1) and the
    // point after it are not there.
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= m; ++j) {
        if (i >= 1 && j >= 1 && cell_.conflict(a, ops[a][i], b, ops[b][j]))
          c.conflicts.op_op.push_back({i, j});
        if (j >= 1 && cell_.conflict(a, points[a][i], b, ops[b][j]))
          c.conflicts.point_op.push_back({i, j});
        if (i >= 1 && cell_.conflict(a, ops[a][i], b, points[b][j]))
          c.conflicts.op_point.push_back({i, j});
        if (cell_.conflict(a, points[a][i], b, points[b][j]))
          c.conflicts.point_point.push_back({i, j});
      }
    return c;
  }

  // The open arm that takes the next decision: the least busy one that may take a task.
  [[nodiscard]] int branching_arm() const {
    int arm = -1;
    for (int k = 0; k < arms_; ++k)
      if (takes_more(k) && (arm < 0 || prefix_[k].busy < prefix_[arm].busy)) arm = k;
    return arm;
  }

  void push(int k, int t) {
    Prefix& p = prefix_[k];
    const int node = last_node(k, t);
    p.busy += leg(k, p.last, node) + work(t);
    p.tasks.push_back(t);
    p.last = node;
    assigned_[t] = 1;
    --remaining_;
  }
  void pop(int k) {
    Prefix& p = prefix_[k];
    const int t = p.tasks.back();
    p.tasks.pop_back();
    const int before = p.tasks.empty() ? 0 : last_node(k, p.tasks.back());
    p.busy -= leg(k, before, p.last) + work(t);
    if (p.tasks.empty()) p.busy = 0.0;  // no drift from repeated sums
    p.last = before;
    assigned_[t] = 0;
    ++remaining_;
  }

  // May arm k close, leaving every unassigned task it serves to another open arm?
  [[nodiscard]] bool may_close(int k) const {
    for (int t = 0; t < inst_.num_tasks(); ++t) {
      if (assigned_[t] || !inst_.serves(k, t)) continue;
      bool other = false;
      for (int l = 0; l < arms_ && !other; ++l)
        other = l != k && !prefix_[l].closed && inst_.serves(l, t);
      if (!other) return false;
    }
    return true;
  }

  void explore(double node_bound) {
    if (remaining_ == 0) return;  // timed when its bound was computed (timing_bound)
    const int k = branching_arm();
    if (k < 0) return;  // a task no open arm serves: the bound was +infinity
    struct Child {
      double bound;
      int task;  // -1: close arm k
    };
    std::vector<Child> children;
    for (int t = 0; t < inst_.num_tasks() && !stopped_; ++t) {
      if (assigned_[t] || !inst_.serves(k, t)) continue;
      push(k, t);
      children.push_back({std::max(node_bound, bound()), t});
      pop(k);
    }
    if (!stopped_ && may_close(k)) {
      prefix_[k].closed = true;
      children.push_back({std::max(node_bound, bound()), -1});
      prefix_[k].closed = false;
    }
    if (stopped_) {
      open_lb_ = std::min(open_lb_, node_bound);
      return;
    }
    std::stable_sort(children.begin(), children.end(),
                     [](const Child& x, const Child& y) { return x.bound < y.bound; });
    for (const Child& c : children) {
      if (stopped_) {
        open_lb_ = std::min(open_lb_, c.bound);
        continue;
      }
      if (!(c.bound < cutoff())) break;  // sorted: the rest cannot improve either
      if (c.task < 0) {
        prefix_[k].closed = true;
        explore(c.bound);
        prefix_[k].closed = false;
      } else {
        push(k, c.task);
        explore(c.bound);
        pop(k);
      }
    }
  }

  const Instance& inst_;
  const CellConflicts& cell_;
  const Termination& stop_;
  Termination inner_stop_;
  int arms_;
  std::vector<double> slack_;
  std::vector<Prefix> prefix_;
  std::vector<char> assigned_;
  int remaining_;
  MultiChainSolver solver_;
  double best_ = kInf;
  double open_lb_ = kInf;  // least bound of the nodes a stop left unexplored
  std::uint64_t nodes_ = 0;
  bool stopped_ = false;
  PlanSearchResult res_;
};

}  // namespace

PlanSearchResult search_plans(const Instance& instance, const CellConflicts& conflicts,
                              const std::vector<Plan>& starts, const Termination& stop) {
  return Search(instance, conflicts, stop).run(starts);
}

}  // namespace duet
