#pragma once
// .rh text to a checked program. Every caller (command lines, the evolution
// loop, MPI evaluators, benchmarks) goes through checkProgram, so a program
// is rejected the same way wherever it comes from.

#include "dsl/Frontend.h"

#include <memory>
#include <string>

namespace ails::loader {

// The text of a .rh file, read up to one byte past the size limit so that the
// front end can say the file is too large. Throws solver::InputError when the
// file cannot be read.
std::string readHeuristicFile(const std::string& path);

// Runs the front end; throws solver::InputError carrying every rendered
// diagnostic ("N error(s) in NAME" and one "NAME:line:col: ..." per error).
std::shared_ptr<const dsl::CheckedProgram> checkProgram(const dsl::SourceFile& file);
// checkProgram on source text that has no file of its own (`name` labels the diagnostics).
std::shared_ptr<const dsl::CheckedProgram> checkSource(const std::string& source, const std::string& name);
// checkProgram on a .rh file.
std::shared_ptr<const dsl::CheckedProgram> loadProgram(const std::string& path);

}  // namespace ails::loader
