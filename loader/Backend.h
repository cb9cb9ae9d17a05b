#pragma once
// Which back end runs a checked .rh program: the LLVM JIT or the reference
// interpreter. One enum for every layer; text only at the edges (command
// lines, the evolution archive's configuration).

#include <optional>
#include <string>
#include <string_view>

namespace ails::loader {

enum class Backend { Jit, Interpreter };

bool jitAvailable();
// "jit" or "interp", the names parseBackend accepts.
std::string_view backendName(Backend backend);
// The back end called `name` ("jit" or "interp"), whether or not this build has it.
std::optional<Backend> backendNamed(std::string_view name);
// "auto" (the JIT when built in, else the interpreter), "jit" or "interp";
// throws solver::InputError otherwise, or for "jit" when the JIT is not built in.
Backend parseBackend(std::string_view name);
// The JIT when built in, else the interpreter.
Backend defaultBackend();

}  // namespace ails::loader
