#include "model/plan.hpp"

#include <cmath>
#include <stdexcept>

#include "model/hash.hpp"

namespace duet {

void validate_plan(const Instance& instance, const Plan& plan) {
  std::vector<int> seen(static_cast<std::size_t>(instance.num_tasks()), 0);
  for (int a = 0; a < kArms; ++a)
    for (const int t : plan.tasks[a]) {
      if (t < 0 || t >= instance.num_tasks())
        throw std::invalid_argument("plan: task index out of range");
      if (instance.nodes(a).node_of_task[t] < 0)
        throw std::invalid_argument("plan: arm " + std::string(1, arm_name(a)) +
                                    " cannot serve task id " +
                                    std::to_string(instance.tasks()[t].id));
      ++seen[t];
    }
  for (int t = 0; t < instance.num_tasks(); ++t)
    if (seen[t] != 1)
      throw std::invalid_argument("plan: task id " + std::to_string(instance.tasks()[t].id) +
                                  (seen[t] ? " is done twice" : " is never done"));
}

std::vector<Operation> operation_chain(const Instance& instance, int arm,
                                       const std::vector<int>& tasks) {
  const ArmNodes& nodes = instance.nodes(arm);
  std::vector<Operation> chain;
  int at = 0;
  auto move_to = [&](int node) {
    chain.push_back({OpKind::Move, at, node, 0.0, nodes.travel_time(at, node).value()});
    at = node;
  };
  for (const int t : tasks) {
    move_to(nodes.node_of_task[t]);
    const double work = instance.tasks()[t].work.value();
    if (work > 0.0) chain.push_back({OpKind::Work, at, at, 0.0, work});
  }
  if (instance.return_home() && !tasks.empty()) move_to(0);
  return chain;
}

TimedEventProblem timed_event_problem(const Instance& instance, const ConflictRelation& relation,
                                      const Plan& plan) {
  const auto ca = operation_chain(instance, 0, plan.tasks[0]);
  const auto cb = operation_chain(instance, 1, plan.tasks[1]);
  std::vector<double> a, b;
  for (const auto& op : ca) a.push_back(op.end - op.start);
  for (const auto& op : cb) b.push_back(op.end - op.start);
  // Point i is the pose after operation i (point 0: home).
  auto point = [](const std::vector<Operation>& c, std::size_t i) {
    const int node = i == 0 ? 0 : c[i - 1].to;
    return ArmState{node, node};
  };
  // The search builds one problem per evaluated plan: a dense relation is read one A state's
  // row at a time against B's precomputed state indices.
  const std::size_t n = ca.size(), m = cb.size();
  std::vector<ArmState> point_b(m + 1), op_b(m + 1);
  std::vector<std::uint32_t> point_bi(m + 1), op_bi(m + 1);
  for (std::size_t j = 0; j <= m; ++j) {
    point_b[j] = point(cb, j);
    op_b[j] = j > 0 ? cb[j - 1].state() : point_b[j];
    point_bi[j] = state_index(point_b[j]);
    op_bi[j] = state_index(op_b[j]);
  }
  auto conflicts_with = [&](ArmState s) {
    const std::uint64_t* row = relation.dense() ? relation.dense_row(s) : nullptr;
    return [&relation, s, row](ArmState other, std::uint32_t ib) {
      return row ? ConflictRelation::row_conflict(row, ib) : relation.conflict(s, other);
    };
  };
  TimedEventConflicts conflicts;
  for (std::size_t i = 0; i <= n; ++i) {
    const auto at_point = conflicts_with(point(ca, i));
    const auto in_op = conflicts_with(i > 0 ? ca[i - 1].state() : point(ca, 0));
    const int ii = static_cast<int>(i);
    for (std::size_t j = 0; j <= m; ++j) {
      const int jj = static_cast<int>(j);
      if (at_point(point_b[j], point_bi[j])) conflicts.point_point.push_back({ii, jj});
      if (i > 0 && in_op(point_b[j], point_bi[j])) conflicts.op_point.push_back({ii, jj});
      if (j == 0) continue;
      if (i > 0 && in_op(op_b[j], op_bi[j])) conflicts.op_op.push_back({ii, jj});
      if (at_point(op_b[j], op_bi[j])) conflicts.point_op.push_back({ii, jj});
    }
  }
  return {std::move(a), std::move(b), std::move(conflicts)};
}

Schedule schedule_from_starts(const Instance& instance, const Plan& plan,
                              const std::vector<double>& start_a,
                              const std::vector<double>& start_b) {
  Schedule s;
  const std::array<const std::vector<double>*, kArms> starts{&start_a, &start_b};
  for (int a = 0; a < kArms; ++a) {
    s.ops[a] = operation_chain(instance, a, plan.tasks[a]);
    if (starts[a]->size() != s.ops[a].size())
      throw std::invalid_argument("schedule: wrong number of start times");
    for (std::size_t k = 0; k < s.ops[a].size(); ++k) {
      const double d = s.ops[a][k].end - s.ops[a][k].start;
      s.ops[a][k].start = (*starts[a])[k];
      s.ops[a][k].end = (*starts[a])[k] + d;
      s.makespan = std::max(s.makespan, s.ops[a][k].end);
    }
  }
  return s;
}

namespace {

nlohmann::json node_name(const Instance& instance, int arm, int node) {
  if (node == 0) return "home";
  return instance.tasks()[instance.nodes(arm).task[node]].id;
}

int node_of(const Instance& instance, int arm, const nlohmann::json& j, const std::string& field) {
  if (j == "home") return 0;
  if (!j.is_number_integer())
    throw std::invalid_argument(field + ": expected a task id or \"home\"");
  const int t = instance.task_index(j.get<int>());
  if (t < 0) throw std::invalid_argument(field + ": no task with id " + j.dump());
  const int node = instance.nodes(arm).node_of_task[t];
  if (node < 0)
    throw std::invalid_argument(field + ": arm " + std::string(1, arm_name(arm)) +
                                " cannot serve task id " + j.dump());
  return node;
}

double time_of(const nlohmann::json& j, const std::string& field) {
  if (!j.is_number()) throw std::invalid_argument(field + ": expected a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw std::invalid_argument(field + ": not finite");
  return v;
}

const nlohmann::json& at(const nlohmann::json& j, const char* key, const std::string& field) {
  if (!j.is_object() || !j.contains(key))
    throw std::invalid_argument(field + "." + key + ": missing");
  return j.at(key);
}

}  // namespace

nlohmann::json plan_to_json(const Instance& instance, const PlanFile& file) {
  nlohmann::json seq, sched;
  for (int a = 0; a < kArms; ++a) {
    const std::string arm(1, arm_name(a));
    nlohmann::json ids = nlohmann::json::array();
    for (const int t : file.plan.tasks[a]) ids.push_back(instance.tasks()[t].id);
    seq[arm] = ids;
    nlohmann::json ops = nlohmann::json::array();
    for (const auto& op : file.schedule.ops[a])
      ops.push_back({{"kind", op.kind == OpKind::Move ? "move" : "work"},
                     {"from", node_name(instance, a, op.from)},
                     {"to", node_name(instance, a, op.to)},
                     {"start", op.start},
                     {"end", op.end}});
    sched[arm] = ops;
  }
  nlohmann::json j = file.meta;
  j["format"] = "duet-plan-1";
  j["instance"] = instance.name();
  j["instance_fingerprint"] = to_hex(instance.fingerprint());
  j["timing"] = file.timing;
  j["sequences"] = seq;
  j["schedule"] = sched;
  j["makespan"] = file.schedule.makespan;
  return j;
}

PlanFile plan_from_json(const Instance& instance, const nlohmann::json& j) {
  PlanFile f;
  if (!j.is_object()) throw std::invalid_argument("plan: expected an object");
  const auto& seq = at(j, "sequences", "plan");
  const auto& sched = at(j, "schedule", "plan");
  for (int a = 0; a < kArms; ++a) {
    const std::string arm(1, arm_name(a));
    const auto& ids = at(seq, arm.c_str(), "sequences");
    if (!ids.is_array()) throw std::invalid_argument("sequences." + arm + ": expected an array");
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const std::string field = "sequences." + arm + "[" + std::to_string(k) + "]";
      const int node = node_of(instance, a, ids[k], field);
      if (node == 0) throw std::invalid_argument(field + ": home is not listed in a sequence");
      f.plan.tasks[a].push_back(instance.nodes(a).task[node]);
    }
    const auto& ops = at(sched, arm.c_str(), "schedule");
    if (!ops.is_array()) throw std::invalid_argument("schedule." + arm + ": expected an array");
    for (std::size_t k = 0; k < ops.size(); ++k) {
      const std::string field = "schedule." + arm + "[" + std::to_string(k) + "]";
      Operation op;
      const auto& kind = at(ops[k], "kind", field);
      if (kind == "move")
        op.kind = OpKind::Move;
      else if (kind == "work")
        op.kind = OpKind::Work;
      else
        throw std::invalid_argument(field + ".kind: expected \"move\" or \"work\"");
      op.from = node_of(instance, a, at(ops[k], "from", field), field + ".from");
      op.to = node_of(instance, a, at(ops[k], "to", field), field + ".to");
      op.start = time_of(at(ops[k], "start", field), field + ".start");
      op.end = time_of(at(ops[k], "end", field), field + ".end");
      f.schedule.ops[a].push_back(op);
    }
  }
  f.schedule.makespan = time_of(at(j, "makespan", "plan"), "makespan");
  if (j.contains("timing") && j.at("timing").is_string())
    f.timing = j.at("timing").get<std::string>();
  for (const auto& [k, v] : j.items())
    if (k != "sequences" && k != "schedule" && k != "makespan" && k != "timing") f.meta[k] = v;
  return f;
}

}  // namespace duet
