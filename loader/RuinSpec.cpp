#include "loader/RuinSpec.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <optional>
#include <sstream>

namespace ails::loader {
namespace {

// name=value: a name of letters, digits and _, a value with no '/' (so that
// the rest of a path never reads as a setting). What the value means is for
// ParameterBinding to say.
bool isAssignment(const std::string& item) {
  const auto equals = item.find('=');
  if (equals == 0 || equals == std::string::npos || equals + 1 == item.size()) return false;
  const bool nameOk = std::all_of(item.begin(), item.begin() + static_cast<std::ptrdiff_t>(equals),
                                  [](unsigned char c) { return std::isalnum(c) || c == '_'; });
  return nameOk && item.find('/', equals) == std::string::npos;
}

// The settings in `text` ("a=1,b=2"; empty items are skipped), or none when it is not such a list.
std::optional<std::vector<std::string>> assignmentList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream list(text);
  for (std::string item; std::getline(list, item, ',');) {
    if (item.empty()) continue;
    if (!isAssignment(item)) return std::nullopt;
    items.push_back(item);
  }
  return items;
}

bool isExistingFile(const std::string& path) {
  std::error_code error;
  return std::filesystem::is_regular_file(path, error);
}

}  // namespace

// A value with ".rh:" whose rest is no list of settings is taken as a path too,
// so that the loader says "no such file" rather than "unknown ruin heuristic".
bool isDslRuin(const std::string& value) {
  return value.find(".rh:") != std::string::npos ||
         (value.size() > 3 && value.compare(value.size() - 3, 3, ".rh") == 0);
}

RuinSpec parseRuinSpec(const std::string& value) {
  if (isExistingFile(value)) return {value, {}};
  for (auto colon = value.rfind(".rh:"); colon != std::string::npos;
       colon = colon == 0 ? std::string::npos : value.rfind(".rh:", colon - 1))
    if (auto settings = assignmentList(value.substr(colon + 4))) return {value.substr(0, colon + 3), *settings};
  return {value, {}};
}

}  // namespace ails::loader
