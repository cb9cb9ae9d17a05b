#include "app/ConfigFile.h"

#include <algorithm>
#include <optional>
#include <sstream>

namespace ails::app {
namespace {

// A value's text without its quoted strings and its trailing comment: what is left of it can
// open or close an array.
std::string withoutStringsAndComment(const std::string& value) {
  std::string code;
  char quote = 0;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const char c = value[i];
    if (quote) {
      if (c == '\\' && quote == '"')
        ++i;  // an escape inside a basic string
      else if (c == quote)
        quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#') {
      break;
    } else {
      code += c;
    }
  }
  return code;
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// a."b".c -> {a, b, c}
std::vector<std::string> dottedParts(const std::string& text) {
  std::vector<std::string> parts;
  std::string part;
  char quote = 0;
  for (const char c : text) {
    if (quote) {
      if (c == quote)
        quote = 0;
      else
        part += c;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '.') {
      parts.push_back(trim(part)), part.clear();
    } else {
      part += c;
    }
  }
  parts.push_back(trim(part));
  return parts;
}

// Where each key and section header of a TOML text is: enough of TOML to find
// a line again (a multi-line array's or string's later lines are skipped).
struct Place {
  std::vector<std::string> path;  // section parts, then the key's parts (none for a header)
  int line = 0, column = 0;
  bool arrayGoesOn = false;  // its array continues on the next lines, which CLI11's reader does not take
};

std::vector<Place> placesIn(const std::string& text) {
  std::vector<Place> places;
  std::vector<std::string> section;
  std::istringstream lines(text);
  std::string line;
  int number = 0, openBrackets = 0;
  bool inLongString = false;
  while (std::getline(lines, line)) {
    ++number;
    const auto countOf = [&line](const std::string& what) {
      int n = 0;
      for (auto at = line.find(what); at != std::string::npos; at = line.find(what, at + what.size())) ++n;
      return n;
    };
    if (inLongString) {
      if (countOf("\"\"\"") % 2 == 1) inLongString = false;
      continue;
    }
    if (openBrackets > 0) {
      openBrackets += countOf("[") - countOf("]");
      continue;
    }
    const std::size_t start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line[start] == '#') continue;
    if (line[start] == '[') {
      const bool arrayOfTables = line.compare(start, 2, "[[") == 0;
      const std::size_t open = start + (arrayOfTables ? 2 : 1);
      const std::size_t close = line.find(']', open);
      if (close == std::string::npos) continue;
      section = dottedParts(line.substr(open, close - open));
      places.push_back({section, number, static_cast<int>(start) + 1});
      continue;
    }
    const std::size_t equals = line.find('=', start);
    if (equals == std::string::npos) continue;
    Place place{section, number, static_cast<int>(start) + 1};
    for (auto& part : dottedParts(line.substr(start, equals - start))) place.path.push_back(part);
    const std::string value = line.substr(equals + 1);
    if (countOf("\"\"\"") % 2 == 1) inLongString = true;
    const std::string code = withoutStringsAndComment(value);
    const auto brackets = std::count(code.begin(), code.end(), '[') - std::count(code.begin(), code.end(), ']');
    openBrackets = static_cast<int>(std::max<long>(0, brackets));
    place.arrayGoesOn = openBrackets > 0;
    places.push_back(std::move(place));
  }
  return places;
}

std::optional<Place> find(const std::vector<Place>& places, const std::vector<std::string>& path) {
  for (const auto& p : places)
    if (p.path == path) return p;
  return std::nullopt;
}

std::string sectionName(const std::vector<std::string>& parents, std::size_t depth) {
  std::string name;
  for (std::size_t i = 0; i < depth; ++i) name += (i ? "." : "") + parents[i];
  return name.empty() ? "the top level" : "[" + name + "]";
}

const CLI::App* subcommandNamed(const CLI::App& app, const std::string& name) {
  const auto found = app.get_subcommands([&name](const CLI::App* s) { return s->get_name() == name; });
  return found.empty() ? nullptr : found.front();
}

std::vector<std::string> subcommandNames(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* s : app.get_subcommands([](const CLI::App* s) { return !s->get_name().empty(); }))
    names.push_back(s->get_name());
  return names;
}

// The names a config key may give an option (as CLI11 matches them).
std::vector<std::string> keyNames(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::Option* o : app.get_options([](const CLI::Option* o) { return o->get_configurable(); })) {
    for (const auto& n : o->get_lnames()) names.push_back(n);
    for (const auto& n : o->get_snames()) names.push_back(n);
  }
  return names;
}

bool takesKey(const CLI::App& app, const std::string& key) {
  const auto names = keyNames(app);
  return std::find(names.begin(), names.end(), key) != names.end();
}

std::string didYouMean(const std::string& given, const std::vector<std::string>& names, const std::string& open,
                       const std::string& close) {
  const std::string nearest = nearestName(given, names);
  return nearest.empty() ? "" : "; did you mean " + open + nearest + close + "?";
}

}  // namespace

std::string nearestName(const std::string& given, const std::vector<std::string>& names) {
  std::string best;
  std::size_t bestDistance = std::max<std::size_t>(2, given.size() / 3) + 1;
  for (const auto& name : names)
    if (const std::size_t d = editDistance(given, name); d < bestDistance) bestDistance = d, best = name;
  return best;
}

std::vector<CLI::ConfigItem> StrictTomlConfig::from_config(std::istream& input) const {
  std::ostringstream buffer;
  buffer << input.rdbuf();
  const std::string text = buffer.str();
  std::istringstream again(text);
  std::vector<CLI::ConfigItem> items = CLI::ConfigTOML::from_config(again);
  const CLI::Option* configOption = root_.get_config_ptr();
  const std::string file =
      configOption && !configOption->results().empty() ? configOption->results().back() : std::string("config");
  const std::vector<Place> places = placesIn(text);
  const auto where = [&](const std::vector<std::string>& path) {
    const auto place = find(places, path);
    return place ? file + ":" + std::to_string(place->line) + ":" + std::to_string(place->column) : file;
  };
  for (const auto& p : places)
    if (p.arrayGoesOn)
      throw CLI::ConfigError(file + ":" + std::to_string(p.line) + ":" + std::to_string(p.column) + ": the array of `" +
                             p.path.back() + "` goes on over several lines; write it on one line");
  for (const auto& item : items) {
    const CLI::App* app = &root_;
    for (std::size_t depth = 0; depth < item.parents.size(); ++depth) {
      const CLI::App* sub = subcommandNamed(*app, item.parents[depth]);
      if (!sub) {
        const std::vector<std::string> section(item.parents.begin(), item.parents.begin() + depth + 1);
        throw CLI::ConfigError(where(section) + ": no command `" + item.parents[depth] + "` for the section " +
                               sectionName(item.parents, depth + 1) +
                               didYouMean(item.parents[depth], subcommandNames(*app), "[", "]"));
      }
      app = sub;
    }
    if (item.name == "++" || item.name == "--" || takesKey(*app, item.name)) continue;
    std::vector<std::string> path = item.parents;
    path.push_back(item.name);
    throw CLI::ConfigError(where(path) + ": " + sectionName(item.parents, item.parents.size()) + " has no key `" +
                           item.name + "`" + didYouMean(item.name, keyNames(*app), "`", "`"));
  }
  return items;
}

}  // namespace ails::app
