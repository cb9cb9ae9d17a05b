#pragma once
// Where a best-known cost comes from when the user does not give --bks: a
// bks.csv (instance,set,n_customers,bks) beside the instance or one folder up,
// or the Cost line of a .sol file of the same name beside it.

#include <optional>
#include <string>

namespace ails::app {

std::optional<double> lookUpBestKnown(const std::string& instancePath, const std::string& instanceName);
// The "n" of the benchmark protocols: the number in "X-n101-k25", else the customer count.
int protocolSize(const std::string& instanceName, int numCustomers);
double gapPercent(double cost, double bestKnown);

}  // namespace ails::app
