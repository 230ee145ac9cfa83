#include "model/plan_file.hpp"

#include <cmath>

#include "core/errors.hpp"
#include "core/files.hpp"
#include "core/hash.hpp"
#include "core/json_input.hpp"
#include "core/limits.hpp"
#include "core/printable.hpp"

namespace duet {
namespace {

double time_of(const nlohmann::json& j, const std::string& field) {
  if (!j.is_number()) throw PlanError(field, "expected a number");
  const double v = j.get<double>();
  // Bounded so that no reader (verify, plot's time axis) meets an absurd span.
  if (!(v >= 0.0 && v <= limits::kMaxPlanTime))
    throw PlanError(field, "must be in [0, " + limits::text(limits::kMaxPlanTime) + "] s (got " +
                               j.dump() + ")");
  return v;
}

const nlohmann::json& at(const nlohmann::json& j, const char* key, const std::string& field) {
  if (!j.is_object() || !j.contains(key)) throw PlanError(field + "." + key, "missing");
  return j.at(key);
}

}  // namespace

nlohmann::json plan_to_json(const Instance& instance, const PlanFile& file) {
  nlohmann::json seq, sched;
  for (int a = 0; a < instance.num_arms(); ++a) {
    const std::string& arm = instance.arm_name(a);
    nlohmann::json ids = nlohmann::json::array();
    for (const int t : file.plan.tasks[a]) ids.push_back(instance.tasks()[t].id);
    seq[arm] = ids;
    nlohmann::json ops = nlohmann::json::array();
    for (const auto& op : file.schedule.ops[a])
      ops.push_back({{"kind", op.kind == OpKind::Move ? "move" : "work"},
                     {"from", instance.node_name(a, op.from)},
                     {"to", instance.node_name(a, op.to)},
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
  if (!j.is_object()) throw PlanError("plan", "expected an object");
  const auto& seq = at(j, "sequences", "plan");
  const auto& sched = at(j, "schedule", "plan");
  // A sequence of an arm the cell does not have is a plan for another cell.
  for (const auto* block : {&seq, &sched})
    if (block->is_object())
      for (const auto& [key, _] : block->items())
        if (instance.arm_index(key) < 0)
          throw PlanError(
              std::string(block == &seq ? "sequences." : "schedule.") + printable(key, 40),
              "the instance has no arm of this name");
  f.plan = Plan(instance.num_arms());
  f.schedule = Schedule(instance.num_arms());
  for (int a = 0; a < instance.num_arms(); ++a) {
    const std::string& arm = instance.arm_name(a);
    const auto& ids = at(seq, arm.c_str(), "sequences");
    if (!ids.is_array()) throw PlanError("sequences." + arm, "expected an array");
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const std::string field = "sequences." + arm + "[" + std::to_string(k) + "]";
      const int node = instance.node_of_name(a, ids[k], field);
      if (node == 0) throw PlanError(field, "home is not listed in a sequence");
      f.plan.tasks[a].push_back(instance.nodes(a).task[node]);
    }
    const auto& ops = at(sched, arm.c_str(), "schedule");
    if (!ops.is_array()) throw PlanError("schedule." + arm, "expected an array");
    for (std::size_t k = 0; k < ops.size(); ++k) {
      const std::string field = "schedule." + arm + "[" + std::to_string(k) + "]";
      Operation op;
      const auto& kind = at(ops[k], "kind", field);
      if (kind == "move")
        op.kind = OpKind::Move;
      else if (kind == "work")
        op.kind = OpKind::Work;
      else
        throw PlanError(field + ".kind", "expected \"move\" or \"work\"");
      op.from = instance.node_of_name(a, at(ops[k], "from", field), field + ".from");
      op.to = instance.node_of_name(a, at(ops[k], "to", field), field + ".to");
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

PlanFile read_plan_file(const Instance& instance, const std::string& path) {
  const std::string text = read_text_file(path);
  const nlohmann::json j = parse_json_as<PlanError>(text, path);
  try {
    return plan_from_json(instance, j);
  } catch (const InputError& e) {
    throw PlanError(path, e.what());
  }
}

void write_plan_file(const Instance& instance, const PlanFile& file, const std::string& path) {
  write_file_atomic(path, plan_to_json(instance, file).dump(2) + "\n");
}

}  // namespace duet
