#pragma once
// What `ails evolve` prints at the end and `ails evolve report` prints from an
// archive: per-generation fitness, per-operator rates, cost, pre-screen
// precision; and the evolution plot (every candidate's fitness in the order made).

#include "evolve/Archive.h"

#include <string>

namespace ails::app {

std::string summarizeEvolution(const evolve::Archive& archive);
std::string evolutionReport(const evolve::Archive& archive);
// Every candidate at its value, by kind, with the generations, the best so far
// and the population's worst (app/EvolutionSvg.cpp); as SVG text or to a file.
std::string evolutionSvg(const evolve::Archive& archive);
void writeEvolutionSvg(const evolve::Archive& archive, const std::string& path);

}  // namespace ails::app
