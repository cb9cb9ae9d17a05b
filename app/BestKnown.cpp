#include "app/BestKnown.h"

#include "solver/SolutionIo.h"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace ails::app {
namespace fs = std::filesystem;

namespace {
std::optional<double> fromCsv(const fs::path& csv, const std::string& name) {
  std::ifstream in(csv);
  std::string line;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string first;
    std::getline(row, first, ',');
    if (first != name) continue;
    std::string field, last;
    while (std::getline(row, field, ',')) last = field;
    try {
      return std::stod(last);
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }
  return std::nullopt;
}
}  // namespace

std::optional<double> lookUpBestKnown(const std::string& instancePath, const std::string& instanceName) {
  const fs::path path(instancePath);
  const std::string stem = path.stem().string();
  const fs::path dir = path.parent_path();
  for (const fs::path& csv : {dir / "bks.csv", dir.parent_path() / "bks.csv"}) {
    if (!fs::exists(csv)) continue;
    if (auto v = fromCsv(csv, instanceName)) return v;
    if (auto v = fromCsv(csv, stem)) return v;
  }
  const fs::path sol = dir / (stem + ".sol");
  if (fs::exists(sol)) {
    try {
      return solver::readSolution(sol.string()).cost;
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }
  return std::nullopt;
}

int protocolSize(const std::string& instanceName, int numCustomers) {
  for (std::size_t at = instanceName.find("-n"); at != std::string::npos; at = instanceName.find("-n", at + 1)) {
    std::size_t end = at + 2;
    while (end < instanceName.size() && std::isdigit(static_cast<unsigned char>(instanceName[end]))) ++end;
    if (end > at + 2 && end - at < 10) return std::stoi(instanceName.substr(at + 2, end - at - 2));
  }
  return numCustomers;
}

double gapPercent(double cost, double bestKnown) { return 100.0 * (cost - bestKnown) / bestKnown; }

}  // namespace ails::app
