#include "app/EvolveResume.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string_view>

namespace ails::app {

std::string shellWord(const std::string& word) {
  const bool plain = !word.empty() && std::all_of(word.begin(), word.end(), [](unsigned char c) {
    return std::isalnum(c) || std::string_view("_-./=:,+@%").find(static_cast<char>(c)) != std::string_view::npos;
  });
  if (plain) return word;
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string durationWord(double seconds) {
  char text[32];
  if (seconds > 0 && std::fmod(seconds, 3600) == 0)
    std::snprintf(text, sizeof text, "%.0fh", seconds / 3600);
  else if (seconds > 0 && std::fmod(seconds, 60) == 0)
    std::snprintf(text, sizeof text, "%.0fmin", seconds / 60);
  else
    std::snprintf(text, sizeof text, "%gs", seconds);
  return text;
}

std::string resumeCommand(const std::string& archive, const std::string& instancesDir,
                          std::optional<double> outageLimitSeconds) {
  std::string command = "ails evolve --resume --archive " + shellWord(archive);
  if (!instancesDir.empty()) command += " --instances-dir " + shellWord(instancesDir);
  if (outageLimitSeconds) command += " --llm-outage-limit " + durationWord(*outageLimitSeconds);
  return command;
}

}  // namespace ails::app
