#include "model/verify.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

namespace duet {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Stay {
  ArmState state;
  double t0;
  double t1;
  std::string what;
};

using ConflictLookup = std::function<bool(int, ArmState, int, ArmState)>;

// The report's errors, the first 20 of them.
struct Errors {
  VerifyReport& rep;
  void operator()(const std::string& e) const {
    if (rep.errors.size() < 20) rep.errors.push_back(e);
  }
};

// Each task exactly once, by an arm that may serve it.
void check_assignment(const Instance& inst, const Plan& plan, const Errors& error) {
  std::vector<int> done(static_cast<std::size_t>(inst.num_tasks()), 0);
  for (int a = 0; a < inst.num_arms(); ++a)
    for (const int t : plan.tasks[a]) {
      if (t < 0 || t >= inst.num_tasks()) {
        error("sequence of arm " + inst.arm_name(a) + " names an unknown task");
        continue;
      }
      ++done[t];
      if (!inst.serves(a, t))
        error("arm " + inst.arm_name(a) + " cannot serve task " +
              std::to_string(inst.tasks()[t].id));
    }
  for (int t = 0; t < inst.num_tasks(); ++t)
    if (done[t] != 1)
      error("task " + std::to_string(inst.tasks()[t].id) + " is done " + std::to_string(done[t]) +
            " times");
}

// Arm a's schedule must be exactly its chain: move to each task in order, work there when the
// task has a work time, and move home at the end when the instance says so. Appends the arm's
// stays (poses and operations, with their intervals) to `timeline`; `last_end` follows the
// latest end.
void check_arm(const Instance& inst, int a, const Plan& plan, const Schedule& schedule, double tol,
               const Errors& error, std::vector<Stay>& timeline, double& last_end) {
  const std::string& arm = inst.arm_name(a);
  const ArmNodes& nodes = inst.nodes(a);
  const auto& ops = schedule.ops[a];
  struct Expected {
    bool move;
    int to;
    double duration;
  };
  std::vector<Expected> expected;
  int at = 0;
  for (const int t : plan.tasks[a]) {
    const int node = nodes.node_of_task[t];
    expected.push_back(
        {true, node, travel_time(inst.arm(a), nodes.config[at], nodes.config[node]).value()});
    if (inst.tasks()[t].work.value() > 0.0)
      expected.push_back({false, node, inst.tasks()[t].work.value()});
    at = node;
  }
  if (inst.return_home() && !plan.tasks[a].empty())
    expected.push_back(
        {true, 0, travel_time(inst.arm(a), nodes.config[at], nodes.config[0]).value()});
  if (ops.size() != expected.size()) {
    error("arm " + arm + ": " + std::to_string(ops.size()) + " operations, its sequence needs " +
          std::to_string(expected.size()));
    return;
  }
  int pos = 0;
  double free_at = 0.0;  // when the previous operation ended
  timeline.push_back({{0, 0}, 0.0, ops.empty() ? kInf : ops[0].start, "arm " + arm + " at home"});
  for (std::size_t k = 0; k < ops.size(); ++k) {
    const Operation& op = ops[k];
    const Expected& ex = expected[k];
    const std::string where = "arm " + arm + " operation " + std::to_string(k + 1);
    if ((op.kind == OpKind::Move) != ex.move || op.from != pos || op.to != ex.to) {
      error(where + ": expected " + (ex.move ? "a move " : "work ") + inst.node_label(a, pos) +
            " -> " + inst.node_label(a, ex.to));
      break;
    }
    if (!(std::isfinite(op.start) && std::isfinite(op.end))) error(where + ": non-finite time");
    if (std::abs((op.end - op.start) - ex.duration) > tol * (1.0 + ex.duration)) {
      std::ostringstream os;
      os << where << ": lasts " << op.end - op.start << " s, the instance gives " << ex.duration
         << " s";
      error(os.str());
    }
    if (op.start < free_at - tol) {
      std::ostringstream os;
      os << where << ": starts at " << op.start << " s, before the previous one ends (" << free_at
         << " s)";
      error(os.str());
    }
    timeline.push_back({op.state(), op.start, op.end, where});
    const double next = k + 1 < ops.size() ? ops[k + 1].start : kInf;
    timeline.push_back(
        {{op.to, op.to}, op.end, next, "arm " + arm + " at " + inst.node_label(a, op.to)});
    pos = op.to;
    free_at = op.end;
    last_end = std::max(last_end, op.end);
  }
}

// For every pair of arms, every pair of states whose time intervals overlap (non-strictly:
// touching is allowed, and a zero-length stay conflicts only strictly inside the other
// interval).
void check_collisions(const std::vector<std::vector<Stay>>& timeline,
                      const ConflictLookup& conflict, double tol, const Errors& error) {
  const int arms = static_cast<int>(timeline.size());
  for (int a = 0; a < arms; ++a)
    for (int b = a + 1; b < arms; ++b)
      for (const Stay& x : timeline[a])
        for (const Stay& y : timeline[b]) {
          if (!(x.t1 > y.t0 + tol && y.t1 > x.t0 + tol)) continue;
          if (!conflict(a, x.state, b, y.state)) continue;
          std::ostringstream os;
          os << "collision: " << x.what << " [" << x.t0 << ", " << x.t1 << "] with " << y.what
             << " [" << y.t0 << ", " << y.t1 << "]";
          error(os.str());
        }
}

// The verifier proper; `conflict(a, sa, b, sb)` looks up the relation of arms a < b.
VerifyReport verify(const Instance& inst, const ConflictLookup& conflict, const Plan& plan,
                    const Schedule& schedule, double tol) {
  VerifyReport rep;
  const Errors error{rep};
  const int arms = inst.num_arms();
  if (plan.arms() != arms || static_cast<int>(schedule.ops.size()) != arms) {
    error("the plan has " + std::to_string(plan.arms()) + " sequences and " +
          std::to_string(schedule.ops.size()) + " timelines for a cell of " + std::to_string(arms) +
          " arms");
    return rep;
  }
  check_assignment(inst, plan, error);
  if (!rep.ok()) return rep;
  std::vector<std::vector<Stay>> timeline(static_cast<std::size_t>(arms));
  double last_end = 0.0;
  for (int a = 0; a < arms; ++a)
    check_arm(inst, a, plan, schedule, tol, error, timeline[a], last_end);
  if (!rep.ok()) return rep;
  if (std::abs(schedule.makespan - last_end) > tol * (1.0 + last_end)) {
    std::ostringstream os;
    os << "makespan " << schedule.makespan << " s, the schedule ends at " << last_end << " s";
    error(os.str());
  }
  check_collisions(timeline, conflict, tol, error);
  return rep;
}

}  // namespace

VerifyReport verify_schedule(const Instance& instance, const CellConflicts& conflicts,
                             const Plan& plan, const Schedule& schedule, double time_tol) {
  return verify(
      instance,
      [&](int a, ArmState sa, int b, ArmState sb) { return conflicts.conflict(a, sa, b, sb); },
      plan, schedule, time_tol);
}

VerifyReport verify_schedule(const Instance& instance, const ConflictRelation& relation,
                             const Plan& plan, const Schedule& schedule, double time_tol) {
  if (instance.num_arms() != 2)
    return {{"a cell of " + std::to_string(instance.num_arms()) +
             " arms is verified against the relations of all its pairs"}};
  return verify(
      instance, [&](int, ArmState sa, int, ArmState sb) { return relation.conflict(sa, sb); }, plan,
      schedule, time_tol);
}

}  // namespace duet
