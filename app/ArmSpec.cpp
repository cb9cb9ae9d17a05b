#include "app/ArmSpec.h"

#include "solver/InputError.h"

#include <algorithm>
#include <cctype>
#include <set>

namespace ails::app {
namespace {

// The flags the harness gives every `ails solve` child, the same for all arms.
const char* const kHarnessFlags[] = {"--time", "--iterations", "--seed", "--out", "--json"};

bool validName(const std::string& name) {
  return !name.empty() && name.size() <= 40 && std::all_of(name.begin(), name.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-' || c == '.' || c == '+';
  });
}

}  // namespace

std::vector<std::string> splitWords(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  bool inWord = false;
  char quote = 0;
  for (char c : text) {
    if (quote) {
      if (c == quote)
        quote = 0;
      else
        word += c;
    } else if (c == '\'' || c == '"') {
      quote = c, inWord = true;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      if (inWord) words.push_back(word), word.clear(), inWord = false;
    } else {
      word += c, inWord = true;
    }
  }
  if (quote) throw solver::InputError("unclosed " + std::string(1, quote) + " in: " + text);
  if (inWord) words.push_back(word);
  return words;
}

ArmSpec parseArmSpec(const std::string& text) {
  const std::string usage = "--arm " + text + ": ";
  const auto equals = text.find('=');
  if (equals == std::string::npos)
    throw solver::InputError(usage + "expected NAME=ails2:DIR, NAME=solve[:ARGS] or NAME=build:PATH[:ARGS]");
  ArmSpec arm;
  arm.name = text.substr(0, equals);
  arm.spec = text.substr(equals + 1);
  if (!validName(arm.name)) throw solver::InputError(usage + "the name must be 1 to 40 letters, digits or _-.+");
  const auto colon = arm.spec.find(':');
  const std::string kind = arm.spec.substr(0, colon);
  const std::string rest = colon == std::string::npos ? "" : arm.spec.substr(colon + 1);
  if (kind == "ails2") {
    arm.kind = ArmSpec::Kind::Ails2;
    arm.ails2Dir = rest;
    if (arm.ails2Dir.empty()) throw solver::InputError(usage + "ails2 needs the folder of run.sh: ails2:DIR");
  } else if (kind == "solve" || kind == "build") {
    arm.kind = ArmSpec::Kind::Solve;
    std::string args = rest;
    if (kind == "build") {
      const auto end = rest.find(':');
      arm.executable = rest.substr(0, end);
      args = end == std::string::npos ? "" : rest.substr(end + 1);
      if (arm.executable.empty())
        throw solver::InputError(usage + "build needs the path of an ails binary: build:PATH");
    }
    arm.solveArgs = splitWords(args);
    for (const std::string& word : arm.solveArgs)
      for (const char* flag : kHarnessFlags)
        if (word.substr(0, word.find('=')) == flag)
          throw solver::InputError(usage + flag +
                                   " is set by the harness for every arm (time budget, seed, solution file)");
  } else {
    throw solver::InputError(usage + "unknown kind '" + kind + "' (ails2:DIR, solve[:ARGS] or build:PATH[:ARGS])");
  }
  return arm;
}

std::vector<ArmSpec> parseArmSpecs(const std::vector<std::string>& texts) {
  std::vector<ArmSpec> arms;
  std::set<std::string> names;
  for (const std::string& text : texts) {
    arms.push_back(parseArmSpec(text));
    if (!names.insert(arms.back().name).second)
      throw solver::InputError("--arm " + text + ": two arms are named " + arms.back().name);
  }
  return arms;
}

}  // namespace ails::app
