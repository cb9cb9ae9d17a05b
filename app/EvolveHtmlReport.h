#pragma once
// `ails evolve report ARCHIVE --html F.html`: the run as one self-contained
// HTML page (inline CSS and SVG, no script, nothing loaded from anywhere):
// the evolution plot, the lineage graph, each generation's population, the
// text report's tables, and every candidate's code with its line diff
// against each parent and its runs, folded in <details>. All text from the
// archive is escaped, and a Content-Security-Policy forbids scripts and loads
// besides, since the archive holds LLM answers.

#include "evolve/Archive.h"

#include <string>

namespace ails::app {

// `plotSvg`: the evolution plot (evolutionSvg); `textReport`:
// what `ails evolve report` prints, markdown.
std::string evolutionHtml(const evolve::Archive& archive, const std::string& plotSvg, const std::string& textReport);

// Throws InputError when `path` cannot be written.
void writeEvolutionHtml(const std::string& path, const evolve::Archive& archive, const std::string& plotSvg,
                        const std::string& textReport);

}  // namespace ails::app
