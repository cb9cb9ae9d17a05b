#pragma once
// The report of a side-by-side comparison, in markdown: the mean gap of every
// arm on every instance, every arm against the first (the reference) over the
// (instance, seed) pairs, speed, and what each figure rests on.

#include "app/RunRecord.h"

#include <string>
#include <vector>

namespace ails::app {

struct PairedReportOptions {
  std::string title;
  std::vector<std::string> arms;  // in report order, the first the reference; empty: as they first appear
  double tieTolerance = 0;        // percentage points of gap
};

std::string pairedReport(const std::vector<RunRecord>& records, const PairedReportOptions& options);
// The arm names in the order they first appear.
std::vector<std::string> armsInOrder(const std::vector<RunRecord>& records);

}  // namespace ails::app
