#pragma once
// Subcommands register themselves: each app/cmd_*.cpp defines one static
// CommandRegistrar, so adding a command never touches main.cpp.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "model/errors.hpp"

namespace duet::app {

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
