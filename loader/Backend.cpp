#include "loader/Backend.h"

#include "solver/InputError.h"

namespace ails::loader {

bool jitAvailable() {
#ifdef AILS_HAVE_JIT
  return true;
#else
  return false;
#endif
}

std::string_view backendName(Backend backend) { return backend == Backend::Jit ? "jit" : "interp"; }

Backend defaultBackend() { return jitAvailable() ? Backend::Jit : Backend::Interpreter; }

Backend parseBackend(std::string_view name) {
  if (name == "auto") return defaultBackend();
  if (name == "interp") return Backend::Interpreter;
  if (name == "jit") {
    if (!jitAvailable()) throw solver::InputError("--backend jit: this build has no JIT (LLVM 16 was not found)");
    return Backend::Jit;
  }
  throw solver::InputError("--backend " + std::string(name) + ": expected auto, jit or interp");
}

}  // namespace ails::loader
