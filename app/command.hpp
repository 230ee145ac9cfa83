#pragma once
// Subcommands register themselves: each app/cmd_*.cpp defines one static
// CommandRegistrar, so adding a command never touches main.cpp.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "core/errors.hpp"

namespace duet::app {

struct CommandSpec {
  int order;  // position in --help
  std::function<void(CLI::App& parent)> setup;
};

std::vector<CommandSpec>& command_registry();

// For commands whose loops poll Termination::interrupted(): SIGINT or SIGTERM asks them to
// stop and write what they have (SIGKILL still ends them at once). Commands that do not call
// this keep the default signal behaviour.
void stop_on_signals();
// Sets the subcommand's action, run with SIGINT and SIGTERM caught (stop_on_signals): for the
// commands that stop early and write what they have.
inline void interruptible(CLI::App* sub, std::function<void()> action) {
  sub->callback([action = std::move(action)] {
    stop_on_signals();
    action();
  });
}

// The command line as typed, for reports.
const std::string& command_line();

struct CommandRegistrar {
  CommandRegistrar(int order, std::function<void(CLI::App&)> setup) {
    command_registry().push_back({order, std::move(setup)});
  }
};

}  // namespace duet::app
