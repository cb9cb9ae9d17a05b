#include "PictureChecks.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ails::test {
namespace {

// The mantissa of a positive value in [1, 10), and its exponent.
std::pair<double, int> split(double v) {
  const int e = static_cast<int>(std::floor(std::log10(v) + 1e-9));
  return {v / std::pow(10.0, e), e};
}

bool isOneTwoFive(double mantissa) {
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (std::abs(mantissa - m) < 1e-6) return true;
  return false;
}

int decimals(const std::string& label) {
  const auto dot = label.find('.');
  return dot == std::string::npos ? 0 : static_cast<int>(label.size() - dot - 1);
}

}  // namespace

void expectRoundLinearTicks(const std::vector<std::string>& labels) {
  ASSERT_GE(labels.size(), 3u) << "too few ticks";
  std::vector<double> v;
  for (const auto& l : labels) v.push_back(std::stod(l));
  const double step = v[1] - v[0];
  ASSERT_GT(step, 0);
  const auto [mantissa, exponent] = split(step);
  EXPECT_TRUE(isOneTwoFive(mantissa)) << "spacing " << step;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) {
      EXPECT_NEAR(v[i] - v[i - 1], step, step * 1e-6) << labels[i];
    }
    EXPECT_NEAR(v[i] / step, std::round(v[i] / step), 1e-6) << labels[i] << " not a multiple of " << step;
    EXPECT_LE(decimals(labels[i]), std::max(0, -exponent)) << labels[i];
  }
}

void expectRoundLogTicks(const std::vector<std::string>& labels) {
  ASSERT_GE(labels.size(), 3u) << "too few ticks";
  double previous = 0;
  for (const auto& l : labels) {
    const double v = std::stod(l);
    ASSERT_GT(v, previous) << l;
    EXPECT_TRUE(isOneTwoFive(split(v).first)) << l;
    EXPECT_LE(decimals(l), std::max(0, -split(v).second)) << l;
    previous = v;
  }
}

}  // namespace ails::test
