#pragma once
// Compiler-style diagnostics: `file:line:col: error[E201]: message`, the source
// line and a caret range; or JSON for machines (the evolution loop feeds them
// back to the LLM). Every phase reports all its errors at once; the first
// kMaxKeptDiagnostics are kept and the rest only counted, so that no input
// makes the output or the memory grow past that.

#include "dsl/Source.h"

#include <string>
#include <vector>

namespace ails::dsl {

struct Diagnostic {
  std::string code;  // E1xx lexical, E2xx syntax, E3xx names and types, E4xx safety limits
  std::string message;
  SourceRange range;
};

constexpr std::size_t kMaxKeptDiagnostics = 100;

class Diagnostics {
 public:
  void error(std::string code, SourceRange range, std::string message);
  bool empty() const { return count_ == 0; }
  std::size_t size() const { return count_; }                    // every error reported, kept or not
  const std::vector<Diagnostic>& list() const { return list_; }  // the first kMaxKeptDiagnostics
  std::size_t notKept() const { return count_ - list_.size(); }

 private:
  std::vector<Diagnostic> list_;
  std::size_t count_ = 0;
  SourceRange lastRange_;  // of the last error, kept or not
  std::string lastMessage_;
};

// Each renders the kept diagnostics, then, when there were more, how many
// were not shown: a line "N more errors not shown", or in JSON a last entry
// {"file", "severity": "note", "message", "count": N}.
std::string renderText(const SourceFile& file, const Diagnostics& diagnostics);
std::string renderJson(const SourceFile& file, const Diagnostics& diagnostics);
// One line per diagnostic, `line:col: error[E..]: message`: the golden-file form.
std::string renderBrief(const SourceFile& file, const Diagnostics& diagnostics);

// The same for a list alone (without the count of errors not kept).
std::string renderText(const SourceFile& file, const std::vector<Diagnostic>& diagnostics);
std::string renderJson(const SourceFile& file, const std::vector<Diagnostic>& diagnostics);

}  // namespace ails::dsl
