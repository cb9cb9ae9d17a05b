#pragma once
// The front end as one call: size limit, lex, parse, check, verify. The
// result is immutable and shared by every back end that runs it.

#include "dsl/Ast.h"
#include "dsl/Diagnostics.h"

#include <memory>
#include <string>

namespace ails::dsl {

constexpr std::size_t kMaxSourceBytes = 256 * 1024;

struct CheckedProgram {
  CheckedProgram(SourceFile f, Program p, std::string c)
      : file(std::move(f)), program(std::move(p)), canonical(std::move(c)) {}
  SourceFile file;
  Program program;
  std::string canonical;  // Formatter output: the identity of the heuristic
};

// E101 in `diagnostics` and false when the file is larger than kMaxSourceBytes.
bool checkSize(const SourceFile& file, Diagnostics& diagnostics);

// Null when the source has errors; they are all in `diagnostics`, for `file`.
std::shared_ptr<const CheckedProgram> compileFrontEnd(const SourceFile& file, Diagnostics& diagnostics);

// "file.rh:12:5" for a runtime fault site.
std::string siteLocation(const CheckedProgram& program, int site);

}  // namespace ails::dsl
