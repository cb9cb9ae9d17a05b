#pragma once
// The two-sided Wilcoxon signed-rank test of paired differences.

#include <vector>

namespace ails::stats {

struct WilcoxonResult {
  int nonZero = 0;     // differences left after dropping the zeros
  double wPlus = 0;    // sum of the ranks of the positive differences
  double wMinus = 0;   // sum of the ranks of the negative differences
  double pValue = 1;   // two-sided
  bool exact = false;  // the exact null distribution, else the normal approximation
};

// Differences with |d| <= zeroTolerance count as zeros and are dropped
// (Wilcoxon's method); the others are ranked by |d|, equal |d| (to a relative
// 1e-9, so that rounding does not split a tie) sharing their average rank. With
// at most kExactLimit differences and no tied ranks, p comes from the exact
// distribution of W+ (counted by dynamic programming); otherwise from the normal
// approximation with the tie correction of the variance and a continuity
// correction of 0.5. No differences left gives p = 1.
WilcoxonResult wilcoxonSignedRank(const std::vector<double>& differences, double zeroTolerance = 0);

inline constexpr int kExactLimit = 50;

// P(W+ <= w) under the null for n untied ranks 1..n (n <= kExactLimit).
double exactSignedRankCdf(int n, double w);

}  // namespace ails::stats
