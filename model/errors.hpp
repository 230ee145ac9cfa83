#pragma once
// The errors a user can see, one class per exit code (README, "Exit codes"):
//   InputError (exit 1)  a file or value the user gave is invalid; field() names what
//                        (an instance key, a plan entry, a TSPLIB line, a path);
//   UsageError (exit 2)  the command line or an option value is wrong (option() names it);
//   NoSolution (exit 3)  the input is valid and no solution exists or none was found;
// anything else is an internal error (exit 4): a bug, or the machine ran out of memory.
#include <stdexcept>
#include <string>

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

struct NoSolution : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace duet
