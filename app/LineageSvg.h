#pragma once
// The lineage of an evolution run as an inline SVG: one column per
// generation, each column's candidates from best (top) to worst, an edge from
// each parent to its child. The best candidate's ancestry and the final
// population's ancestry are drawn strong, everything else faint, so that the
// picture stays readable with hundreds of candidates. Each node links to
// "#c<id>" and names the candidate in its tooltip.

#include "evolve/CandidateRecord.h"

#include <string>
#include <vector>

namespace ails::app {

// `populations[g]`: generation g's population, best first.
std::string lineageSvg(const std::vector<evolve::CandidateRecord>& candidates,
                       const std::vector<std::vector<long long>>& populations);

}  // namespace ails::app
