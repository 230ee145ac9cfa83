#pragma once
// Helpers of the sweep tests: a small sweep spec, and the parts of a sweep's records and report
// that do not depend on where and when the runs ran.
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support.hpp"

namespace duet::test {

// 12 jobs: tiny.json and an 8-task random cell x the GA (3 generations), the memetic search
// (100 children: deterministic) and the relaxation's LP bound x seeds 1 and 2, 20 s each.
inline std::string write_sweep_spec(const std::string& dir) {
  const nlohmann::json spec = {
      {"name", "cli"},
      {"instances",
       {{{"file", source_path("tests/data/tiny.json")}},
        {{"generate", "random --tasks 8 --seed 1 --restricted 0.5"}}}},
      {"methods",
       {{{"name", "ga"}, {"solve", {{"method", "sync-ga"}, {"generations", 3}}}},
        {{"name", "memetic"},
         {"solve", {{"method", "memetic"}, {"children", 100}, {"generations", 3}}}},
        {{"name", "lp"}, {"bound", {{"branch_and_cut", false}, {"iterations", 300}}}}}},
      {"seeds", "1..2"},
      {"time_limits", {20}}};
  const std::string path = dir + "/spec.json";
  std::ofstream(path) << spec.dump(2);
  return path;
}

// Every record's result fields (and its plan file), by job id: what the runs found, without the
// host, the clock and the resources.
inline std::map<std::string, std::string> deterministic_records(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir + "/records")) {
    const nlohmann::json r = nlohmann::json::parse(read_text(e.path().string()));
    nlohmann::json keep;
    for (const char* key : {"job", "definition", "status", "makespan", "lower_bound", "upper_bound",
                            "gap", "verified", "seed", "time_limit", "instance", "method", "tours",
                            "error", "interrupted", "plan"})
      if (r.contains(key)) keep[key] = r[key];
    nlohmann::json values = nlohmann::json::array();
    for (const auto& p : r["history"]) values.push_back(p[1]);
    keep["history_values"] = values;
    if (r["plan"].is_string())
      keep["plan_text"] = read_text(dir + "/" + r["plan"].get<std::string>());
    out[r["job"].get<std::string>()] = keep.dump();
  }
  return out;
}

// report/summary.csv without its time columns (time_to_1pct, mean_wall).
inline std::string summary_without_times(const std::string& dir) {
  std::istringstream in(read_text(dir + "/report/summary.csv"));
  std::string line, out;
  std::vector<int> drop;
  for (int row = 0; std::getline(in, line); ++row) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (row == 0)
      for (int k = 0; k < static_cast<int>(cells.size()); ++k)
        if (cells[k] == "time_to_1pct" || cells[k] == "mean_wall") drop.push_back(k);
    for (int k = 0; k < static_cast<int>(cells.size()); ++k)
      if (std::find(drop.begin(), drop.end(), k) == drop.end()) out += cells[k] + ",";
    out += "\n";
  }
  return out;
}

}  // namespace duet::test
