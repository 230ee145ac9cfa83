#pragma once
// The errors a user can see, one class per exit code (README, "Exit codes"):
//   InputError (exit 1)  a file or value the user gave is invalid; field() names what
//                        (an instance key, a plan entry, a TSPLIB line, a path);
//   UsageError (exit 2)  the command line or an option value is wrong (option() names it);
//   NoSolution (exit 3)  the input is valid and no solution exists or none was found (also
//                        none within the time limit);
// anything else is an internal error (exit 4): a bug, or the machine ran out of memory.
// Exit 5 is no error: a command that catches SIGINT/SIGTERM was stopped by one (app/main.cpp).
#include <stdexcept>
#include <string>

#include "model/status.hpp"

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

// `status`: Infeasible (none exists, or none was found by a search that ended on its own),
// TimeLimit or Interrupted (a stop came before any solution).
class NoSolution : public std::runtime_error {
 public:
  explicit NoSolution(const std::string& message, SolveStatus status = SolveStatus::Infeasible)
      : std::runtime_error(message), status_(status) {}
  [[nodiscard]] SolveStatus status() const { return status_; }

 private:
  SolveStatus status_;
};

}  // namespace duet
