#include "solvers/seed/sync_plan.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <limits>

namespace duet {

SyncEvaluator::SyncEvaluator(const Instance& instance, const ConflictRelation& relation)
    : instance_(&instance), relation_(&relation) {
  if (instance.num_arms() != kPaperArms)
    throw UsageError("instance", "the seed's synchronized plans have two arms; this cell has " +
                                     std::to_string(instance.num_arms()));
  for (int a = 0; a < kPaperArms; ++a) {
    const ArmNodes& nodes = instance.nodes(a);
    work_[a].assign(static_cast<std::size_t>(nodes.size()), 0.0);
    for (int v = 1; v < nodes.size(); ++v)
      work_[a][v] = instance.tasks()[nodes.task[v]].work.value();
  }
}

SyncEvaluation SyncEvaluator::evaluate(const SyncPlan& plan) const {
  SyncEvaluation e;
  int at_a = 0, at_b = 0;
  const auto& sa = plan.steps[0];
  const auto& sb = plan.steps[1];
  for (std::size_t k = 0; k < sa.size(); ++k) {
    const int na = sa[k] == kIdle ? at_a : sa[k];
    const int nb = sb[k] == kIdle ? at_b : sb[k];
    const double ta = sa[k] == kIdle ? 0.0 : step_time(0, at_a, na);
    const double tb = sb[k] == kIdle ? 0.0 : step_time(1, at_b, nb);
    e.makespan += std::max(ta, tb);
    e.conflicts += relation_->conflict({at_a, na}, {at_b, nb});
    at_a = na;
    at_b = nb;
  }
  return e;
}

StepTimes SyncEvaluator::steps(const SyncPlan& plan) const {
  StepTimes st;
  for (int a = 0; a < kPaperArms; ++a) {
    int at = 0;
    for (const int v : plan.steps[a]) {
      const int to = v == kIdle ? at : v;
      st.state[a].push_back({at, to});
      st.duration[a].push_back(v == kIdle ? 0.0 : step_time(a, at, to));
      at = to;
    }
  }
  return st;
}

SyncPlan SyncEvaluator::align(const Plan& plan) const {
  return *align(plan, Termination::never());
}

std::optional<SyncPlan> SyncEvaluator::align(const Plan& plan, const Termination& stop) const {
  // Destination nodes of each arm's moves (tasks, then home).
  std::array<std::vector<int>, kPaperArms> dest;
  for (int a = 0; a < kPaperArms; ++a) {
    for (const int t : plan.tasks[a]) dest[a].push_back(instance_->nodes(a).node_of_task[t]);
    if (instance_->return_home() && !plan.tasks[a].empty()) dest[a].push_back(0);
  }
  const int p = static_cast<int>(dest[0].size());
  const int q = static_cast<int>(dest[1].size());
  auto node = [&](int a, int i) { return i == 0 ? 0 : dest[a][static_cast<std::size_t>(i - 1)]; };
  // Cost = (conflicting steps, time), compared lexicographically.
  struct Cell {
    int conflicts = std::numeric_limits<int>::max();
    double time = std::numeric_limits<double>::infinity();
    std::int8_t from = -1;  // 0: both moved, 1: only A, 2: only B
  };
  const auto width = static_cast<std::size_t>(q + 1);
  std::vector<Cell> dp(static_cast<std::size_t>(p + 1) * width);
  auto cell = [&](int i, int j) -> Cell& { return dp[static_cast<std::size_t>(i) * width + j]; };
  cell(0, 0) = {0, 0.0, -1};
  auto relax = [&](int i, int j, int conflicts, double time, std::int8_t from) {
    Cell& c = cell(i, j);
    if (conflicts < c.conflicts || (conflicts == c.conflicts && time < c.time))
      c = {conflicts, time, from};
  };
  for (int i = 0; i <= p; ++i) {
    if (stop.should_stop()) return std::nullopt;
    for (int j = 0; j <= q; ++j) {
      const Cell c = cell(i, j);
      if (c.from < 0 && (i | j) != 0) continue;
      const int ua = node(0, i), ub = node(1, j);
      if (i < p && j < q) {
        const int va = node(0, i + 1), vb = node(1, j + 1);
        relax(i + 1, j + 1, c.conflicts + relation_->conflict({ua, va}, {ub, vb}),
              c.time + std::max(step_time(0, ua, va), step_time(1, ub, vb)), 0);
      }
      if (i < p) {
        const int va = node(0, i + 1);
        relax(i + 1, j, c.conflicts + relation_->conflict({ua, va}, {ub, ub}),
              c.time + step_time(0, ua, va), 1);
      }
      if (j < q) {
        const int vb = node(1, j + 1);
        relax(i, j + 1, c.conflicts + relation_->conflict({ua, ua}, {ub, vb}),
              c.time + step_time(1, ub, vb), 2);
      }
    }
  }
  SyncPlan out;
  for (int i = p, j = q; i > 0 || j > 0;) {
    const std::int8_t from = cell(i, j).from;
    out.steps[0].push_back(from == 2 ? kIdle : node(0, i));
    out.steps[1].push_back(from == 1 ? kIdle : node(1, j));
    if (from != 2) --i;
    if (from != 1) --j;
  }
  for (auto& s : out.steps) std::reverse(s.begin(), s.end());
  return out;
}

Plan plan_of(const Instance& instance, const SyncPlan& sync) {
  Plan plan(kPaperArms);
  for (int a = 0; a < kPaperArms; ++a)
    for (const int v : sync.steps[a])
      if (v != kIdle && v != 0) plan.tasks[a].push_back(instance.nodes(a).task[v]);
  return plan;
}

Schedule step_schedule(const SyncEvaluator& eval, const SyncPlan& sync,
                       const std::array<std::vector<double>, kPaperArms>& start) {
  const Instance& inst = eval.instance();
  const StepTimes st = eval.steps(sync);
  Schedule s(kPaperArms);
  for (int a = 0; a < kPaperArms; ++a)
    for (int k = 0; k < sync.size(); ++k) {
      if (sync.steps[a][k] == kIdle) continue;
      const ArmState x = st.state[a][k];
      const double t = start[a][k];
      const double move = inst.nodes(a).travel_time(x.u, x.v).value();
      s.ops[a].push_back({OpKind::Move, x.u, x.v, t, t + move});
      if (st.duration[a][k] > move)
        s.ops[a].push_back({OpKind::Work, x.v, x.v, t + move, t + st.duration[a][k]});
      s.makespan = std::max(s.makespan, t + st.duration[a][k]);
    }
  return s;
}

Schedule sync_schedule(const SyncEvaluator& eval, const SyncPlan& sync) {
  const StepTimes st = eval.steps(sync);
  std::array<std::vector<double>, kPaperArms> start;
  double t = 0.0;
  for (int k = 0; k < sync.size(); ++k) {
    for (auto& s : start) s.push_back(t);
    t += std::max(st.duration[0][k], st.duration[1][k]);
  }
  return step_schedule(eval, sync, start);
}

}  // namespace duet
