#pragma once
// Plan files (JSON), the one format every command reads and writes a plan in:
//   "sequences": {"A": [task ids], "B": [task ids]},
//   "schedule": {"A": [{"kind": "move"|"work", "from": node, "to": node, "start": s,
//                       "end": e}, ...], "B": [...]},
//   "makespan": seconds,
// with nodes as task ids or "home", plus "format", "timing" (sync, paper-async,
// exact-async), "instance", "instance_fingerprint", "method", "seed", "status" and
// "settings" (the options that determine the plan).
#include <nlohmann/json.hpp>
#include <string>

#include "model/instance.hpp"
#include "model/plan.hpp"

namespace duet {

struct PlanFile {
  Plan plan;
  Schedule schedule;
  std::string timing;                              // "sync", "paper-async", "exact-async"
  nlohmann::json meta = nlohmann::json::object();  // method, seed, settings, ...
};

nlohmann::json plan_to_json(const Instance& instance, const PlanFile& file);
// Parses a plan file against the instance: node names must exist and belong to the arm.
// Times are read as written (the verifier checks them) but must lie in
// [0, limits::kMaxPlanTime]. Throws PlanError naming the entry.
PlanFile plan_from_json(const Instance& instance, const nlohmann::json& j);

// Reads a plan file through parse_json (depth limit, duplicate keys); every error is a
// PlanError (or InputError) that starts with the path.
PlanFile read_plan_file(const Instance& instance, const std::string& path);
// Writes it atomically.
void write_plan_file(const Instance& instance, const PlanFile& file, const std::string& path);

}  // namespace duet
