#pragma once
// What `ails evolve` prints when a run stops before its end (an LLM endpoint
// that stayed down): the command that continues it, ready to paste.

#include <optional>
#include <string>

namespace ails::app {

// `word` as the shell reads it back: as it is when plain, else in single quotes.
std::string shellWord(const std::string& word);
// Seconds as --llm-outage-limit reads them back: "30min", "2h", "45s".
std::string durationWord(double seconds);
// `ails evolve --resume --archive A`, with --instances-dir and --llm-outage-limit when they were given.
std::string resumeCommand(const std::string& archive, const std::string& instancesDir,
                          std::optional<double> outageLimitSeconds);

}  // namespace ails::app
