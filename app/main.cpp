// duet: plan, time and bound two-arm task sequences. A thin shell over the libraries:
// every subcommand lives in its own app/cmd_*.cpp and registers itself.
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <exception>
#include <iostream>

#include "app/command.hpp"
#include "solvers/core/termination.hpp"

namespace duet::app {
std::vector<CommandSpec>& command_registry() {
  static std::vector<CommandSpec> registry;
  return registry;
}
}  // namespace duet::app

namespace {
extern "C" void on_sigint(int) {
  duet::interrupt_flag().store(true);
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"duet: collision-free task planning for two arms sharing a planar cell"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "duet 0.1.0");
  auto& registry = duet::app::command_registry();
  std::sort(registry.begin(), registry.end(),
            [](const auto& a, const auto& b) { return a.order < b.order; });
  for (const auto& spec : registry) spec.setup(app);
  std::signal(SIGINT, on_sigint);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const duet::app::NoSolution& e) {
    std::cerr << "duet: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "duet: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
