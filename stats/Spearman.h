#pragma once
// Spearman's rank correlation: Pearson's correlation of the ranks, equal
// values sharing their average rank.

#include <vector>

namespace ails::stats {

// Ranks 1..n of `values`, ties given the mean of the ranks they span.
std::vector<double> averageRanks(const std::vector<double>& values);
// rho of x and y (x[i] and y[i] belong together). Throws std::invalid_argument
// when the lengths differ or there are fewer than 2 pairs; 0 when either is constant.
double spearman(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace ails::stats
