#pragma once
// Plain and per-group means.

#include <cstddef>
#include <string>
#include <vector>

namespace ails::stats {

// The arithmetic mean; 0 for no values.
double mean(const std::vector<double>& values);

struct GroupMean {
  std::string group;
  double mean = 0;
  std::size_t count = 0;
};

// The mean of the values of each group (groups[i] is the group of values[i]), in
// the order the groups first appear. Throws std::invalid_argument when the
// lengths differ.
std::vector<GroupMean> groupMeans(const std::vector<std::string>& groups, const std::vector<double>& values);

}  // namespace ails::stats
