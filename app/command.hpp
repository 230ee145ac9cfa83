#pragma once
// Subcommands register themselves: each app/cmd_*.cpp defines one static
// CommandRegistrar, so adding a command never touches main.cpp.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace duet::app {

// Thrown by a command that ran correctly but whose answer is "no solution"
// (an infeasible problem): exit code 3 instead of the input-error code 1.
struct NoSolution : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct CommandSpec {
  int order;  // position in --help
  std::function<void(CLI::App& parent)> setup;
};

std::vector<CommandSpec>& command_registry();

struct CommandRegistrar {
  CommandRegistrar(int order, std::function<void(CLI::App&)> setup) {
    command_registry().push_back({order, std::move(setup)});
  }
};

}  // namespace duet::app
