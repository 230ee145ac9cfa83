#pragma once
// The errors a user can see, one class per exit code (ExitCode below; README, "Exit codes"):
//   InputError (exit 1)  a file or value the user gave is invalid; field() names what
//                        (an instance key, a plan entry, a TSPLIB line, a path);
//   UsageError (exit 2)  the command line or an option value is wrong (option() names it);
//   NoSolution (exit 3)  the input is valid and the command has no solution to give: none
//                        exists, none was found, or none within the time limit. Solvers do not
//                        throw it: they return their status with or without a solution
//                        (status.hpp); a command throws it when its result holds none;
//   RunFailure (exit 6)  a program duet started, or jobs it ran, failed (sbatch, a sweep's jobs);
// anything else is an internal error (exit 4): a bug, or the machine ran out of memory.
// Exit 5 is no error: a command that catches SIGINT/SIGTERM was stopped by one (app/main.cpp).
#include <stdexcept>
#include <string>

#include "core/status.hpp"

namespace duet {

class InputError : public std::runtime_error {
 public:
  // `message` has the form "field: reason"; the field is the text before the first ": ".
  explicit InputError(const std::string& message)
      : std::runtime_error(message), field_(message.substr(0, message.find(": "))) {}
  InputError(const std::string& field, const std::string& reason)
      : std::runtime_error(field + ": " + reason), field_(field) {}
  [[nodiscard]] const std::string& field() const { return field_; }

 private:
  std::string field_;
};

struct InstanceError : InputError {
  using InputError::InputError;
};
struct PlanError : InputError {
  using InputError::InputError;
};
struct TimedEventError : InputError {
  using InputError::InputError;
};
struct TsplibError : InputError {
  using InputError::InputError;
};

class UsageError : public std::invalid_argument {
 public:
  UsageError(const std::string& option, const std::string& reason)
      : std::invalid_argument(option + ": " + reason), option_(option) {}
  [[nodiscard]] const std::string& option() const { return option_; }

 private:
  std::string option_;
};

// `status`: Infeasible (none exists), NotFound (none was found by a method that ended on its
// own), TimeLimit or Interrupted (a stop came before any solution).
class NoSolution : public std::runtime_error {
 public:
  explicit NoSolution(const std::string& message, SolveStatus status = SolveStatus::Infeasible)
      : std::runtime_error(message), status_(status) {}
  [[nodiscard]] SolveStatus status() const { return status_; }

 private:
  SolveStatus status_;
};

class RunFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The exit code of every duet command (README, "Exit codes").
enum class ExitCode : int {
  Ok = 0,           // done; also a solve stopped by its time limit with a plan
  InputError = 1,   // InputError
  UsageError = 2,   // UsageError, CLI11's parse errors
  NoSolution = 3,   // NoSolution
  Internal = 4,     // any other exception: a bug, or out of memory
  Interrupted = 5,  // SIGINT or SIGTERM stopped the command after it wrote what it had
  RunFailure = 6,   // RunFailure
};
constexpr int code(ExitCode e) {
  return static_cast<int>(e);
}

// How a command whose result has status `s` and no solution ends: Interrupted for a signal,
// NoSolution otherwise.
constexpr ExitCode exit_code_without_solution(SolveStatus s) {
  return s == SolveStatus::Interrupted ? ExitCode::Interrupted : ExitCode::NoSolution;
}

}  // namespace duet
