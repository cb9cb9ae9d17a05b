#pragma once
// An llvm::Error as text, for the exceptions and messages of the JIT.

#include <llvm/Support/Error.h>
#include <llvm/Support/raw_ostream.h>

#include <string>

namespace ails::jit {

inline std::string describe(llvm::Error error) {
  std::string text;
  llvm::raw_string_ostream out(text);
  out << error;
  return text;
}

}  // namespace ails::jit
