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

std::optional<Backend> backendNamed(std::string_view name) {
  for (const Backend b : {Backend::Jit, Backend::Interpreter})
    if (name == backendName(b)) return b;
  return std::nullopt;
}

Backend defaultBackend() { return jitAvailable() ? Backend::Jit : Backend::Interpreter; }

Backend parseBackend(std::string_view name) {
  if (name == "auto") return defaultBackend();
  const std::optional<Backend> named = backendNamed(name);
  if (!named) throw solver::InputError("--backend " + std::string(name) + ": expected auto, jit or interp");
  if (*named == Backend::Jit && !jitAvailable())
    throw solver::InputError("--backend jit: this build has no JIT (LLVM 16 was not found)");
  return *named;
}

}  // namespace ails::loader
