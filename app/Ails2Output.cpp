#include "app/Ails2Output.h"

#include <map>
#include <sstream>

namespace ails::app {
namespace {

const std::string kPrefix = "solution quality:";

// "key: value" pairs after the prefix; the values with a locale-dependent format (gap, eta, omega) are not used.
std::optional<Ails2Improvement> parseLine(const std::string& line) {
  if (line.rfind(kPrefix, 0) != 0) return std::nullopt;
  std::istringstream in(line.substr(kPrefix.size()));
  std::map<std::string, std::string> fields{{"quality", ""}};
  std::string word, key = "quality";
  while (in >> word) {
    if (word.back() == ':')
      key = word.substr(0, word.size() - 1);
    else
      fields[key] = word, key.clear();
  }
  try {
    Ails2Improvement i;
    i.cost = std::stod(fields.at("quality"));
    i.routes = std::stoi(fields.at("K"));
    i.iteration = std::stoll(fields.at("iteration"));
    i.seconds = std::stod(fields.at("time"));
    return i;
  } catch (const std::exception&) {
    return std::nullopt;  // a line cut short when the process was killed
  }
}

}  // namespace

std::vector<Ails2Improvement> parseAils2Output(const std::string& output) {
  std::vector<Ails2Improvement> out;
  std::istringstream in(output);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (auto improvement = parseLine(line)) out.push_back(*improvement);
  }
  return out;
}

std::optional<Ails2Improvement> bestWithinBudget(const std::vector<Ails2Improvement>& improvements,
                                                 double budgetSeconds) {
  std::optional<Ails2Improvement> best;
  for (const Ails2Improvement& i : improvements)
    if (i.seconds <= budgetSeconds && (!best || i.cost < best->cost)) best = i;
  return best;
}

}  // namespace ails::app
