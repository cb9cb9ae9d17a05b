#pragma once
// The benchmark protocols of docs/BENCHMARK.md.

#include <optional>
#include <string>
#include <vector>

namespace ails::app {

struct Protocol {
  std::string name;
  std::vector<std::string> instances;
  double timeFactor;  // seconds per unit of n
  int seeds;
  std::string use;
};

const std::vector<Protocol>& protocols();
std::optional<Protocol> findProtocol(const std::string& name);

}  // namespace ails::app
