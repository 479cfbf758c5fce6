// Errors as data: a parameter or input problem is reported as "file:line: key: message", never asserted.
#pragma once
#include <optional>
#include <stdexcept>
#include <string>

namespace apex {

struct Error {
  std::string file;     ///< path as given by the user; may be empty
  int line = 0;         ///< 1-based source line; 0 when unknown
  std::string key;      ///< dotted key path, e.g. "engine.idle_rpm"; may be empty
  std::string message;  ///< what is wrong, in words

  std::string to_string() const {
    std::string s;
    if (!file.empty()) s += file + ":";
    if (line > 0) s += std::to_string(line) + ":";
    if (!s.empty()) s += " ";
    if (!key.empty()) s += key + ": ";
    return s + message;
  }
};

/// Thrown by loaders and caught at the command-line boundary (exit code 2). Never thrown from inside a step.
class InputError : public std::runtime_error {
 public:
  explicit InputError(Error e) : std::runtime_error(e.to_string()), error_(std::move(e)) {}
  const Error& error() const { return error_; }

 private:
  Error error_;
};

/// The physics engine refused a state apex handed it (an ODE error or failed internal check). Its checks run
/// before ODE's, so this is a bug to report, not a user error; the command-line boundary prints it (exit 3) after
/// the run's files are closed by unwinding.
class PhysicsEngineError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace apex
