#pragma once
// What the subcommands share: binding an options table to flags, printing JSON.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "core/errors.hpp"
#include "core/files.hpp"
#include "core/options.hpp"
#include "model/conflict_cache.hpp"
#include "model/instance.hpp"

namespace duet::app {

// Adds one flag per entry of the table (--name-with-dashes; a bool that defaults to true
// becomes --no-name). Values are parsed and range-checked by the table itself, so a bad value
// is a UsageError naming the flag. The table's fields must outlive the parse.
void add_options(CLI::App* sub, OptionTable table);

// Prints JSON to stdout (pretty, newline-terminated); never throws on invalid UTF-8.
void print_json(const nlohmann::json& j);

// Two distinct arms of the instance named "X,Y" (a flag's value, e.g. --arms A,C): their
// indices in the order given. Throws UsageError(flag, ...) naming the problem.
std::pair<int, int> parse_arm_pair(const Instance& instance, const std::string& text,
                                   const std::string& flag);

// The non-default settings of the given tables, one line on stderr ("settings: ...").
void log_settings(const std::vector<std::string>& non_defaults);

}  // namespace duet::app
