#pragma once
// What every picture's test checks of its axes: tick labels that are round numbers.

#include <string>
#include <vector>

namespace ails::test {

// Evenly spaced, the spacing 1, 2 or 5 times a power of ten, each label a
// multiple of it written with no more decimals than the spacing needs.
void expectRoundLinearTicks(const std::vector<std::string>& labels);
// Each label 1, 2 or 5 times a power of ten, increasing.
void expectRoundLogTicks(const std::vector<std::string>& labels);

}  // namespace ails::test
