#include "solver/SolutionIo.h"

#include "solver/InputError.h"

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
  if (!out) throw InputError(path + ": cannot open for writing");
  out << formatSolution(solution, cost);
  if (!out) throw InputError(path + ": write failed");
}

SolutionFile parseSolution(const std::string& text, const std::string& fileName) {
  SolutionFile result;
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string first;
    if (!(words >> first)) continue;
    if (first == "Route" || first == "route") {
      std::size_t colon = line.find(':');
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
      result.solution.routes.push_back(std::move(route));
    } else if (first == "Cost" || first == "cost") {
      std::string value;
      double cost = 0;
      if (!(words >> value)) throw inputErrorAt(fileName, lineNo, "expected 'Cost N'");
      auto [p, ec] = std::from_chars(value.data(), value.data() + value.size(), cost);
      if (ec != std::errc() || p != value.data() + value.size() || !std::isfinite(cost))
        throw inputErrorAt(fileName, lineNo, "expected a number after 'Cost', found '" + value + "'");
      result.cost = cost;
    } else {
      throw inputErrorAt(fileName, lineNo, "expected 'Route #k: ...' or 'Cost N', found '" + first + "'");
    }
  }
  if (result.solution.routes.empty()) throw InputError(fileName + ": no routes");
  return result;
}

SolutionFile readSolution(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parseSolution(buffer.str(), path);
}

}  // namespace ails::solver
