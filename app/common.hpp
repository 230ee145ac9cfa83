#pragma once
// Small helpers shared by the subcommands: output, files.
#include <nlohmann/json.hpp>
#include <string>

namespace duet::app {

// Prints JSON to stdout (pretty, newline-terminated).
void print_json(const nlohmann::json& j);

// Writes `text` to `path` atomically (temporary file in the same folder, then rename),
// so that a crash never leaves a half-written file.
void write_file_atomic(const std::string& path, const std::string& text);

// Reads a whole file; throws "cannot read PATH" on failure.
std::string read_file(const std::string& path);

}  // namespace duet::app

#include <CLI/CLI.hpp>

#include "model/conflict_cache.hpp"

namespace duet::app {

// Flags that control how the conflict relation is obtained, shared by every command
// that needs it.
struct RelationFlags {
  double tolerance = ConflictOptions{}.tolerance_mm;
  std::string cache_dir = default_cache_directory();
  bool no_cache = false;
  int threads = 0;
  std::uint64_t dense_limit = ConflictOptions{}.dense_limit;
};
void add_relation_flags(CLI::App* sub, RelationFlags& flags);
LoadedRelation load_relation(const Instance& instance, const RelationFlags& flags);

// Parses a node name of arm `arm`: "home" or a task id the arm may serve.
int parse_node(const Instance& instance, int arm, const std::string& text);
// The inverse: "home" or the task id.
nlohmann::json node_json(const Instance& instance, int arm, int node);

}  // namespace duet::app
