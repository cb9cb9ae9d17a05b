#pragma once
// AILS-II's adaptive parameters (DiversityControl/*.java): the perturbation
// degree omega of each ruin heuristic, the reference distance d_r decaying
// from dMax to dMin, and the acceptance threshold with its decaying eta.

#include <algorithm>
#include <cmath>
#include <limits>

namespace ails::solver {

// Mean over a sliding horizon: the first `window` values are averaged
// exactly, later ones with weight 1/window (paper, equation for d_k).
class DynamicMean {
 public:
  explicit DynamicMean(int window) : window_(std::max(1, window)) {}
  void add(double x) {
    count_ = std::min(count_ + 1, window_);
    value_ += (x - value_) / count_;
  }
  double value() const { return value_; }

 private:
  int window_;
  int count_ = 0;
  double value_ = 0;
};

// A factor that goes from `from` to `to` geometrically over the expected
// number of iterations of the run, one step per call.
class GeometricDecay {
 public:
  GeometricDecay(double from, double to) : value_(from), from_(from), to_(to) {}
  void step(double expectedIterations) {
    const double alpha = std::pow(to_ / from_, 1.0 / std::max(1.0, expectedIterations));
    value_ = std::clamp(value_ * alpha, std::min(from_, to_), std::max(from_, to_));
  }
  double value() const { return value_; }

 private:
  double value_, from_, to_;
};

// omega_k of one ruin heuristic: every gamma uses it is scaled by d_r / d_k.
class OmegaControl {
 public:
  OmegaControl(double initial, int gamma, int numCustomers)
      : omega_(initial), max_(std::max(1.0, numCustomers - 2.0)), gamma_(gamma), meanDistance_(gamma) {
    omega_ = std::clamp(omega_, 1.0, max_);
  }
  int omega() const { return static_cast<int>(omega_); }
  double value() const { return omega_; }
  void record(double distance, double referenceDistance) {
    meanDistance_.add(distance);
    if (++uses_ % gamma_ != 0) return;
    omega_ = std::clamp(omega_ * referenceDistance / std::max(meanDistance_.value(), 1e-9), 1.0, max_);
  }

 private:
  double omega_, max_;
  int gamma_;
  long long uses_ = 0;
  DynamicMean meanDistance_;
};

// theta = f_low + eta (f_mean - f_low): f_low is the best local optimum of the
// current and last window of gamma iterations, f_mean the dynamic mean.
class AcceptanceCriterion {
 public:
  AcceptanceCriterion(double etaMin, double etaMax, int gamma) : eta_(etaMax, etaMin), gamma_(gamma), mean_(gamma) {}

  bool accept(double cost, double expectedIterations) {
    mean_.add(cost);
    ++iterations_;
    if (iterations_ % gamma_ == 0) {
      lowest_ = windowLowest_;
      windowLowest_ = std::numeric_limits<double>::infinity();
    }
    windowLowest_ = std::min(windowLowest_, cost);
    lowest_ = std::min(lowest_, cost);
    eta_.step(expectedIterations);
    threshold_ = lowest_ + eta_.value() * (mean_.value() - lowest_);
    return cost <= threshold_ + 1e-9;
  }
  double eta() const { return eta_.value(); }

 private:
  GeometricDecay eta_;
  int gamma_;
  DynamicMean mean_;
  long long iterations_ = 0;
  double lowest_ = std::numeric_limits<double>::infinity();
  double windowLowest_ = std::numeric_limits<double>::infinity();
  double threshold_ = 0;
};

}  // namespace ails::solver
