#include "solver/SolutionIo.h"

#include "solver/InputError.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace ails::solver {

std::string formatCost(double cost) {
  std::ostringstream out;
  if (std::fabs(cost - std::round(cost)) < 1e-9) {
    out << static_cast<long long>(std::llround(cost));
  } else {
    out.precision(15);
    out << cost;
  }
  return out.str();
}

std::string formatSolution(const Solution& solution, double cost) {
  std::ostringstream out;
  int k = 0;
  for (const auto& route : solution.routes) {
    if (route.empty()) continue;
    out << "Route #" << ++k << ":";
    for (int c : route) out << ' ' << c;
    out << '\n';
  }
  out << "Cost " << formatCost(cost) << '\n';
  return out.str();
}

void writeSolution(const std::string& path, const Solution& solution, double cost) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw inputErrorIn(path, "cannot open for writing");
  out << formatSolution(solution, cost);
  if (!out) throw inputErrorIn(path, "write failed");
}

namespace {

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

std::vector<int> parseRoute(const std::string& line, const std::string& fileName, int lineNo) {
  const std::size_t colon = line.find(':');
  if (colon == std::string::npos) throw inputErrorAt(fileName, lineNo, "expected 'Route #k: customers...'");
  std::istringstream customers(line.substr(colon + 1));
  std::vector<int> route;
  std::string token;
  while (customers >> token) {
    int c = 0;
    auto [p, ec] = std::from_chars(token.data(), token.data() + token.size(), c);
    if (ec != std::errc() || p != token.data() + token.size())
      throw inputErrorAt(fileName, lineNo, "expected a customer number, found '" + token + "'");
    route.push_back(c);
  }
  return route;
}

double parseCost(const std::string& value, const std::string& fileName, int lineNo) {
  double cost = 0;
  auto [p, ec] = std::from_chars(value.data(), value.data() + value.size(), cost);
  if (value.empty() || ec != std::errc() || p != value.data() + value.size() || !std::isfinite(cost))
    throw inputErrorAt(fileName, lineNo, "expected a number after 'Cost', found '" + value + "'");
  return cost;
}

}  // namespace

SolutionFile parseSolution(const std::string& text, const std::string& fileName) {
  SolutionFile result;
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    line = trimmed(line);
    if (line.empty()) continue;
    // "key value" or "key: value", as the vrplib package reads and writes them.
    const std::size_t keyEnd = line.find_first_of(": \t");
    const std::string key = line.substr(0, keyEnd);
    if (key == "Route" || key == "route") {
      result.solution.routes.push_back(parseRoute(line, fileName, lineNo));
      continue;
    }
    std::string value = keyEnd == std::string::npos ? "" : line.substr(keyEnd);
    value = trimmed(value);
    if (!value.empty() && value.front() == ':') value = trimmed(value.substr(1));
    const bool isWord = !key.empty() && std::isalpha(static_cast<unsigned char>(key.front()));
    if (!isWord || value.empty())
      throw inputErrorAt(fileName, lineNo, "expected 'Route #k: ...', 'Cost N' or 'key: value', found '" + line + "'");
    if (key == "Cost" || key == "cost") {
      if (result.cost) throw inputErrorAt(fileName, lineNo, "a second Cost line");
      result.cost = parseCost(value, fileName, lineNo);
    } else {
      result.ignoredKeys.push_back(key);
    }
  }
  if (result.solution.routes.empty()) throw inputErrorIn(fileName, "no routes");
  return result;
}

SolutionFile readSolution(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw inputErrorIn(path, "cannot open file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parseSolution(buffer.str(), path);
}

}  // namespace ails::solver
