#pragma once
// .rh text to a checked program. Every caller (command lines, the evolution
// loop, MPI evaluators, benchmarks) goes through checkProgram, so a program
// is rejected the same way wherever it comes from.

#include "dsl/Frontend.h"

#include <memory>
#include <string>

namespace ails::loader {

// A .rh file, read up to one byte past the size limit, with the size of the
// whole file so that the front end can say how large it is (E101). Throws
// solver::InputError when the file cannot be read.
dsl::SourceFile readHeuristicSource(const std::string& path);
// The text of a .rh file; also throws solver::InputError, giving the size,
// when the file is larger than a heuristic may be.
std::string readHeuristicFile(const std::string& path);

// Runs the front end; throws solver::InputError carrying every rendered
// diagnostic ("N error(s) in NAME" and one "NAME:line:col: ..." per error).
std::shared_ptr<const dsl::CheckedProgram> checkProgram(const dsl::SourceFile& file);
// checkProgram on source text that has no file of its own (`name` labels the diagnostics).
std::shared_ptr<const dsl::CheckedProgram> checkSource(const std::string& source, const std::string& name);
// checkProgram on a .rh file.
std::shared_ptr<const dsl::CheckedProgram> loadProgram(const std::string& path);

}  // namespace ails::loader
