#include "stats/Means.h"

#include <map>
#include <stdexcept>

namespace ails::stats {

double mean(const std::vector<double>& values) {
  if (values.empty()) return 0;
  double sum = 0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

std::vector<GroupMean> groupMeans(const std::vector<std::string>& groups, const std::vector<double>& values) {
  if (groups.size() != values.size()) throw std::invalid_argument("groupMeans: one group per value is needed");
  std::vector<GroupMean> out;
  std::map<std::string, std::size_t> position;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const auto [at, added] = position.try_emplace(groups[i], out.size());
    if (added) out.push_back({groups[i], 0, 0});
    GroupMean& g = out[at->second];
    g.mean += values[i];
    ++g.count;
  }
  for (GroupMean& g : out) g.mean /= static_cast<double>(g.count);
  return out;
}

}  // namespace ails::stats
