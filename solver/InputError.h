#pragma once
// An error the user caused (a bad file, a bad flag): reported as a message that
// says what and where, with a non-zero exit, never as a crash.

#include <stdexcept>
#include <string>

namespace ails::solver {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "file:line: message", the location prefix compilers use.
inline InputError inputErrorAt(const std::string& file, int line, const std::string& message) {
  return InputError(file + ":" + std::to_string(line) + ": " + message);
}

}  // namespace ails::solver
