#include "dsl/Frontend.h"

#include "dsl/Checker.h"
#include "dsl/Formatter.h"
#include "dsl/FuelCost.h"
#include "dsl/Parser.h"
#include "dsl/Verifier.h"

namespace ails::dsl {

bool checkSize(const SourceFile& file, Diagnostics& diagnostics) {
  if (file.size() <= kMaxSourceBytes) return true;
  diagnostics.error("E101", {0, 0},
                    "file is " + std::to_string(file.size()) + " bytes; a heuristic may have at most " +
                        std::to_string(kMaxSourceBytes));
  return false;
}

std::shared_ptr<const CheckedProgram> compileFrontEnd(const SourceFile& file, Diagnostics& diagnostics) {
  if (!checkSize(file, diagnostics)) return nullptr;
  std::optional<Program> program = parse(file, diagnostics);
  if (!program) return nullptr;
  if (!check(*program, diagnostics, &file)) return nullptr;
  if (!verify(*program, diagnostics)) return nullptr;
  assignFuelCosts(*program);
  std::string canonical = format(*program);
  // Formatting indents and spaces the text; what checks must still check once formatted.
  if (canonical.size() > kMaxSourceBytes) {
    diagnostics.error("E101", {0, 0},
                      "formatted, the heuristic is " + std::to_string(canonical.size()) +
                          " bytes; a heuristic may have at most " + std::to_string(kMaxSourceBytes));
    return nullptr;
  }
  return std::make_shared<const CheckedProgram>(file, std::move(*program), std::move(canonical));
}

std::string siteLocation(const CheckedProgram& program, int site) {
  if (site < 0 || site >= static_cast<int>(program.program.sites.size())) return program.file.name();
  const LineColumn at = program.file.locate(program.program.sites[site].begin);
  return program.file.name() + ":" + std::to_string(at.line) + ":" + std::to_string(at.column);
}

}  // namespace ails::dsl
