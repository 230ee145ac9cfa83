#include "app/common.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace duet::app {

void print_json(const nlohmann::json& j) {
  std::cout << j.dump(2) << "\n";
}

void write_file_atomic(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  if (target.has_parent_path()) fs::create_directories(target.parent_path());
  const fs::path tmp = target.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, target);
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace duet::app

namespace duet::app {

void add_relation_flags(CLI::App* sub, RelationFlags& flags) {
  sub->add_option("--tolerance", flags.tolerance,
                  "conflict tolerance in mm: shadows closer than this may count as conflicting")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("--cache-dir", flags.cache_dir, "folder of the conflict-relation cache")
      ->capture_default_str();
  sub->add_flag("--no-cache", flags.no_cache, "neither read nor write the relation cache");
  sub->add_option("--threads", flags.threads, "threads for building the relation (0: all cores)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option(
         "--dense-limit", flags.dense_limit,
         "largest number of state pairs precomputed; above it conflicts are computed on demand")
      ->capture_default_str();
}

LoadedRelation load_relation(const Instance& instance, const RelationFlags& flags) {
  ConflictOptions options;
  options.tolerance_mm = flags.tolerance;
  options.threads = flags.threads;
  options.dense_limit = flags.dense_limit;
  CacheOptions cache;
  if (!flags.no_cache) cache.directory = flags.cache_dir;
  return load_or_build_relation(instance, options, cache);
}

int parse_node(const Instance& instance, int arm, const std::string& text) {
  if (text == "home") return 0;
  int id = 0;
  std::size_t used = 0;
  try {
    id = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty())
    throw std::runtime_error("node '" + text + "': expected \"home\" or a task id");
  const int t = instance.task_index(id);
  if (t < 0) throw std::runtime_error("node '" + text + "': no task with this id");
  const int node = instance.nodes(arm).node_of_task[t];
  if (node < 0)
    throw std::runtime_error(std::string("node '") + text + "': arm " + arm_name(arm) +
                             " cannot serve this task");
  return node;
}

nlohmann::json node_json(const Instance& instance, int arm, int node) {
  if (node == 0) return "home";
  return instance.tasks()[instance.nodes(arm).task[node]].id;
}

}  // namespace duet::app
