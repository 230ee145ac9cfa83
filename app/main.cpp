// duet: plan, time and bound two-arm task sequences. A thin shell over the libraries:
// every subcommand lives in its own app/cmd_*.cpp and registers itself.
//
// Exit codes (duet::ExitCode in core/errors.hpp, README): 0 ok (also a solve or bound stopped
// by its time limit: status time_limit), 1 input error, 2 usage error, 3 no solution, 4 internal
// error, 5 interrupted: SIGINT or SIGTERM arrived, and the command stopped early after writing
// what it had (solve: its best plan, bound: its report, both with status interrupted; nothing
// half-written), 6 a program duet ran, or a sweep's jobs, failed.
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <exception>
#include <iostream>
#include <new>

#include "app/command.hpp"
#include "core/errors.hpp"
#include "core/printable.hpp"
#include "core/termination.hpp"

namespace {
using duet::ExitCode;

// The handler stays installed: `timeout` and batch schedulers signal the command and its
// process group, so one stop request can arrive twice.
extern "C" void on_signal(int) {
  duet::interrupt_flag().store(true);
}

std::string& command_line_text() {
  static std::string text;
  return text;
}
}  // namespace

namespace duet::app {
std::vector<CommandSpec>& command_registry() {
  static std::vector<CommandSpec> registry;
  return registry;
}

void stop_on_signals() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

const std::string& command_line() {
  return command_line_text();
}
}  // namespace duet::app

namespace {

// Every message is one line of at most duet::kMaxMessageBytes: control bytes and invalid
// UTF-8 from the input (a key, a TSPLIB line, a path) are escaped as \xNN, never printed raw.
std::string one_line(const std::string& s) {
  return duet::message_line(s);
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"duet: collision-free task planning for 2 to 16 robot arms sharing a planar cell"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "duet 0.1.0");
  auto& registry = duet::app::command_registry();
  std::sort(registry.begin(), registry.end(),
            [](const auto& a, const auto& b) { return a.order < b.order; });
  for (const auto& spec : registry) spec.setup(app);
  for (int k = 0; k < argc; ++k)
    command_line_text() += (k ? " " : "") + std::string(k ? argv[k] : "duet");
  // Only commands that called stop_on_signals() catch signals; the others die by them.
  auto interrupted = [] { return duet::interrupt_flag().load(); };
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "duet: usage: " << one_line(e.what()) << " (see --help)\n";
    return code(ExitCode::UsageError);
  } catch (const duet::UsageError& e) {
    std::cerr << "duet: usage: " << one_line(e.what()) << "\n";
    return code(ExitCode::UsageError);
  } catch (const duet::InputError& e) {
    std::cerr << "duet: error: " << one_line(e.what()) << "\n";
    return code(ExitCode::InputError);
  } catch (const duet::NoSolution& e) {
    if (interrupted()) {  // stopped before anything was found: nothing was written
      std::cerr << "duet: interrupted: " << one_line(e.what()) << "\n";
      return code(ExitCode::Interrupted);
    }
    std::cerr << "duet: " << one_line(e.what()) << "\n";
    return code(ExitCode::NoSolution);
  } catch (const duet::RunFailure& e) {
    std::cerr << "duet: failed: " << one_line(e.what()) << "\n";
    return code(ExitCode::RunFailure);
  } catch (const std::bad_alloc&) {
    std::cerr << "duet: internal error: out of memory\n";
    return code(ExitCode::Internal);
  } catch (const std::exception& e) {
    std::cerr << "duet: internal error: " << one_line(e.what()) << "\n";
    return code(ExitCode::Internal);
  }
  if (interrupted()) {
    std::cerr << "duet: interrupted by a signal: stopped early with the best result so far\n";
    return code(ExitCode::Interrupted);
  }
  return code(ExitCode::Ok);
}
