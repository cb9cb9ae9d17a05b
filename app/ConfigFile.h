#pragma once
// The TOML reader behind `--config`: CLI11's, which ignores what no option
// takes, made strict. A key or section that names no option or command is an
// error (exit 2) that says the file:line:col, the key in its section, and the
// nearest valid name by edit distance: "run.toml:2:1: [evolve] has no key
// `populaton`; did you mean `population`?".

#include <CLI/CLI.hpp>

#include <istream>
#include <memory>
#include <string>
#include <vector>

namespace ails::app {

class StrictTomlConfig : public CLI::ConfigTOML {
 public:
  // `root`: the program's App, whose commands are the sections.
  explicit StrictTomlConfig(const CLI::App& root) : root_(root) {}
  std::vector<CLI::ConfigItem> from_config(std::istream& input) const override;

 private:
  const CLI::App& root_;
};

// The valid name nearest to `given` (Levenshtein distance), or "" when none is
// near enough to be a likely misspelling.
std::string nearestName(const std::string& given, const std::vector<std::string>& names);

}  // namespace ails::app
