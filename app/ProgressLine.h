#pragma once
// The live progress line on stderr (elapsed, iterations, iterations/s, best,
// gap, omega per heuristic); redrawn in place on a terminal, one line every
// ten seconds otherwise. Also records the improvement trace.

#include "solver/Ails.h"

#include <optional>
#include <string>
#include <vector>

namespace ails::app {

struct TracePoint {
  double seconds;
  long long iteration;
  double bestCost;
};

class ProgressLine : public solver::SearchObserver {
 public:
  ProgressLine(bool show, std::optional<double> bestKnown);
  void onImprovement(const solver::SearchProgress& p) override;
  void onTick(const solver::SearchProgress& p) override;
  void finish();
  const std::vector<TracePoint>& trace() const { return trace_; }

 private:
  void draw(const solver::SearchProgress& p);
  bool show_, terminal_;
  std::optional<double> bestKnown_;
  double lastPrinted_ = -1e9;
  bool drawn_ = false;
  std::vector<TracePoint> trace_;
};

void writeTraceCsv(const std::string& path, const std::vector<TracePoint>& trace);

// "h:mm:ss" for a duration in seconds (negative ones as 0).
std::string formatClock(double seconds);

}  // namespace ails::app
