#pragma once
// Compiler-style diagnostics: `file:line:col: error[E201]: message`, the source
// line and a caret range; or JSON for machines (the evolution loop feeds them
// back to the LLM). Every phase reports all its errors at once.

#include "dsl/Source.h"

#include <string>
#include <vector>

namespace ails::dsl {

struct Diagnostic {
  std::string code;  // E1xx lexical, E2xx syntax, E3xx names and types, E4xx safety limits
  std::string message;
  SourceRange range;
};

class Diagnostics {
 public:
  void error(std::string code, SourceRange range, std::string message);
  bool empty() const { return list_.empty(); }
  std::size_t size() const { return list_.size(); }
  const std::vector<Diagnostic>& list() const { return list_; }

 private:
  std::vector<Diagnostic> list_;
};

std::string renderText(const SourceFile& file, const std::vector<Diagnostic>& diagnostics);
std::string renderJson(const SourceFile& file, const std::vector<Diagnostic>& diagnostics);
// One line per diagnostic, `line:col: error[E..]: message`: the golden-file form.
std::string renderBrief(const SourceFile& file, const std::vector<Diagnostic>& diagnostics);

}  // namespace ails::dsl
