#include "stats/Wilcoxon.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace ails::stats {
namespace {

bool sameMagnitude(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(a, b); }

// How many of the 2^n sign patterns of ranks 1..n give each rank sum W+ = 0..n(n+1)/2.
std::vector<std::uint64_t> signedRankCounts(int n) {
  std::vector<std::uint64_t> counts(n * (n + 1) / 2 + 1, 0);
  counts[0] = 1;
  for (int rank = 1, top = 0; rank <= n; ++rank) {
    top += rank;
    for (int w = top; w >= rank; --w) counts[w] += counts[w - rank];
  }
  return counts;
}

double normalTwoSided(double wPlus, int n, double tieTerm) {
  const double mean = n * (n + 1) / 4.0;
  const double variance = n * (n + 1) * (2.0 * n + 1) / 24.0 - tieTerm / 48.0;
  if (variance <= 0) return 1;
  const double z = std::max(0.0, std::abs(wPlus - mean) - 0.5) / std::sqrt(variance);
  return std::min(1.0, std::erfc(z / std::sqrt(2.0)));
}

}  // namespace

double exactSignedRankCdf(int n, double w) {
  if (n < 0 || n > kExactLimit) throw std::invalid_argument("exactSignedRankCdf: n outside 0..50");
  const std::vector<std::uint64_t> counts = signedRankCounts(n);
  const double total = std::ldexp(1.0, n);
  double below = 0;
  for (int v = 0; v < static_cast<int>(counts.size()) && v <= w; ++v) below += static_cast<double>(counts[v]);
  return below / total;
}

WilcoxonResult wilcoxonSignedRank(const std::vector<double>& differences, double zeroTolerance) {
  std::vector<double> kept;
  for (double d : differences)
    if (std::abs(d) > zeroTolerance) kept.push_back(d);
  WilcoxonResult r;
  r.nonZero = static_cast<int>(kept.size());
  if (kept.empty()) return r;
  std::sort(kept.begin(), kept.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });

  bool tiedRanks = false;
  double tieTerm = 0;  // sum of t^3 - t over groups of t equal magnitudes
  for (std::size_t first = 0; first < kept.size();) {
    std::size_t end = first + 1;
    while (end < kept.size() && sameMagnitude(std::abs(kept[end - 1]), std::abs(kept[end]))) ++end;
    const double t = static_cast<double>(end - first);
    const double averageRank = (static_cast<double>(first + 1) + static_cast<double>(end)) / 2;
    for (std::size_t i = first; i < end; ++i) (kept[i] > 0 ? r.wPlus : r.wMinus) += averageRank;
    if (t > 1) tiedRanks = true, tieTerm += t * t * t - t;
    first = end;
  }

  const int n = r.nonZero;
  r.exact = n <= kExactLimit && !tiedRanks;
  if (r.exact) {
    // The null distribution is symmetric: twice the smaller tail.
    const double tail = exactSignedRankCdf(n, std::min(r.wPlus, r.wMinus));
    r.pValue = std::min(1.0, 2 * tail);
  } else {
    r.pValue = normalTwoSided(r.wPlus, n, tieTerm);
  }
  return r;
}

}  // namespace ails::stats
