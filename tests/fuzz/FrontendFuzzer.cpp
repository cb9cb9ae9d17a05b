// libFuzzer target over the front end alone (no JIT, no run): each input is
// .rh source, lexed, parsed, checked, verified and formatted. Findings: a
// crash or sanitizer report; a rejection without a diagnostic or with a
// malformed one (no E-code, outside the file); and a broken round trip:
// fmt(x) (the parse-only formatter, as `ails-dsl fmt` runs it) must parse and
// be a fixed point, must check exactly when x checks (then it is x's
// canonical form, and a deep copy of the checked tree formats to it too), and
// must fail with the same error codes when x fails the checker.

#include "dsl/AstClone.h"
#include "dsl/Formatter.h"
#include "dsl/Frontend.h"
#include "dsl/Parser.h"
#include "tests/fuzz/Finding.h"

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace {

using namespace ails;
using ails::test::finding;

std::string codes(const dsl::Diagnostics& diagnostics) {
  std::string out;
  for (const auto& d : diagnostics.list()) out += d.code + " ";
  return out;
}

void checkDiagnostics(const dsl::SourceFile& file, const dsl::Diagnostics& diagnostics) {
  if (diagnostics.empty()) finding("rejected without a diagnostic", file.text());
  for (const auto& d : diagnostics.list()) {
    const bool wellFormed = d.code.size() == 4 && d.code[0] == 'E' && !d.message.empty();
    if (!wellFormed || d.range.begin > d.range.end || d.range.end > file.text().size())
      finding("malformed diagnostic " + d.code + " [" + std::to_string(d.range.begin) + ", " +
                  std::to_string(d.range.end) + ") " + d.message,
              file.text());
  }
  (void)dsl::renderBrief(file, diagnostics);
  // A binary input has thousands of lexical errors; rendering them all with source lines and
  // as JSON would take most of the time without reaching other code.
  const auto& all = diagnostics.list();
  const std::vector<dsl::Diagnostic> first(all.begin(), all.begin() + std::min<std::size_t>(all.size(), 8));
  (void)dsl::renderText(file, first);
  (void)dsl::renderJson(file, first);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string source(reinterpret_cast<const char*>(data), size);
  const dsl::SourceFile file("fuzz.rh", source);
  dsl::Diagnostics diagnostics;
  const auto program = dsl::compileFrontEnd(file, diagnostics);
  if (program && !diagnostics.empty()) finding("accepted with diagnostics: " + codes(diagnostics), source);
  if (!program) checkDiagnostics(file, diagnostics);

  dsl::Diagnostics syntax;
  const auto parsed = dsl::parse(file, syntax);
  if (!parsed) {
    if (program) finding("compiles but does not parse", source);
    return 0;
  }
  const std::string formatted = dsl::format(*parsed);
  dsl::Diagnostics formattedDiagnostics;
  const auto formattedProgram = dsl::compileFrontEnd(dsl::SourceFile("formatted.rh", formatted), formattedDiagnostics);
  if (program) {
    if (!formattedProgram) finding("checks, but its fmt output does not: " + codes(formattedDiagnostics), source);
    if (program->canonical != formatted) finding("fmt output and canonical form differ", source);
    if (formattedProgram->canonical != formatted) finding("fmt is not idempotent", source);
    if (dsl::format(dsl::cloneProgram(program->program)) != formatted)
      finding("a deep copy formats differently", source);
    for (int site = 0; site < static_cast<int>(program->program.sites.size()); ++site)
      (void)dsl::siteLocation(*program, site);
    return 0;
  }
  if (formattedProgram) finding("fails the checker, but its fmt output checks", source);
  if (codes(formattedDiagnostics) != codes(diagnostics))
    finding("fmt output fails with other errors: " + codes(diagnostics) + "became " + codes(formattedDiagnostics),
            source);
  dsl::Diagnostics reparseErrors;
  const auto reparsed = dsl::parse(dsl::SourceFile("formatted.rh", formatted), reparseErrors);
  if (!reparsed) finding("fmt output does not parse: " + codes(reparseErrors), source);
  if (dsl::format(*reparsed) != formatted) finding("fmt is not idempotent", source);
  return 0;
}
