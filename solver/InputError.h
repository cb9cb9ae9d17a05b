#pragma once
// An error the user caused (a bad file, a bad flag): reported as a message that
// says what and where, with a non-zero exit, never as a crash.

#include <stdexcept>
#include <string>

namespace ails::solver {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  // what() is "file:line: message" (or "file: message" when line is 0).
  InputError(std::string file, int line, const std::string& message)
      : std::runtime_error(located(file, line, message)), file_(std::move(file)), line_(line) {}

  // A text that names its locations itself (a list of diagnostics); the first is given apart.
  static InputError withText(const std::string& text, std::string file, int line) {
    InputError e(text);
    e.file_ = std::move(file), e.line_ = line;
    return e;
  }

  // Where, when known: empty and 0 otherwise (the message then names it, if anything does).
  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  static std::string located(const std::string& file, int line, const std::string& message) {
    std::string text = file;
    if (line > 0) text.append(":").append(std::to_string(line));
    return text.append(": ").append(message);
  }

  std::string file_;
  int line_ = 0;
};

// "file:line: message", the location prefix compilers use.
inline InputError inputErrorAt(const std::string& file, int line, const std::string& message) {
  return InputError(file, line, message);
}

// "file: message", for what concerns the whole file.
inline InputError inputErrorIn(const std::string& file, const std::string& message) {
  return InputError(file, 0, message);
}

}  // namespace ails::solver
