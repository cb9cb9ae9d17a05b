#include "app/OptionChecks.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <map>

namespace ails::app {
namespace {

std::string inQuotes(const std::string& value) { return "'" + value + "'"; }

bool isDigits(const std::string& text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](unsigned char c) { return c >= '0' && c <= '9'; });
}

// Decimal only, in 64 bits, and written without leading zeros, so that
// CLI11's own conversion (strtoull / strtoll, base 0) reads what was meant.
CLI::Validator decimalInteger(bool isSigned) {
  return CLI::Validator(
      [isSigned](std::string& value) -> std::string {
        const bool negative = isSigned && !value.empty() && value.front() == '-';
        std::string digits = negative ? value.substr(1) : value;
        if (!isDigits(digits))
          return inQuotes(value) + (isSigned ? " is not a whole number" : " is not a whole number of 0 or more");
        digits.erase(0, std::min(digits.find_first_not_of('0'), digits.size() - 1));
        std::uint64_t magnitude = 0;
        const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), magnitude);
        const std::uint64_t limit = !isSigned  ? std::numeric_limits<std::uint64_t>::max()
                                    : negative ? std::uint64_t{1} << 63
                                               : (std::uint64_t{1} << 63) - 1;
        if (error != std::errc{} || magnitude > limit) return inQuotes(value) + " is too large";
        value = (negative && magnitude != 0 ? "-" : "") + digits;
        return {};
      },
      "", "decimal integer");
}

CLI::Validator finiteNumber() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        char* end = nullptr;
        const double number = std::strtod(value.c_str(), &end);
        if (value.empty() || *end != '\0' || !std::isfinite(number)) return inQuotes(value) + " is not a finite number";
        return {};
      },
      "", "finite number");
}

// The type CLI11 reads the option as: "UINT", "INT", "FLOAT", "TEXT", ... (before the checks' descriptions).
std::string typeOf(const CLI::Option& option) {
  const std::string name = option.get_type_name();
  return name.substr(0, name.find(':'));
}

// A number for which `holds` is true, else `what` is said of it.
CLI::Validator numberThat(bool (*holds)(double), const std::string& what, const std::string& description) {
  return CLI::Validator(
      [holds, what](std::string& value) -> std::string {
        char* end = nullptr;
        const double number = std::strtod(value.c_str(), &end);
        if (value.empty() || *end != '\0') return inQuotes(value) + " is not a number";
        return holds(number) ? std::string() : inQuotes(value) + " " + what;
      },
      description, description);
}

}  // namespace

CLI::Validator positiveNumber() {
  return numberThat([](double x) { return x > 0; }, "is not above 0", "POSITIVE");
}

CLI::Validator nonNegativeNumber() {
  return numberThat([](double x) { return x >= 0; }, "is below 0", "NONNEGATIVE");
}

void checkNumericOptions(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    if (option->get_expected_max() == 0) continue;  // a flag
    const std::string type = typeOf(*option);
    // Integers are rewritten before the other checks (a range) read them; a float's unit is turned into a number first.
    if (type == "UINT" || type == "INT")
      option->transform(decimalInteger(type == "INT"));
    else if (type == "FLOAT")
      option->check(finiteNumber());
  }
  for (CLI::App* command : app.get_subcommands([](CLI::App*) { return true; })) checkNumericOptions(*command);
}

CLI::Validator durationInSeconds() {
  static const std::map<std::string, double> kUnits{{"", 1}, {"s", 1}, {"m", 60}, {"min", 60}, {"h", 3600}};
  return CLI::Validator(
      [](std::string& value) -> std::string {
        const auto unitAt = value.find_last_not_of("abcdefghijklmnopqrstuvwxyz") + 1;
        const auto unit = kUnits.find(value.substr(unitAt));
        char* end = nullptr;
        const std::string number = value.substr(0, unitAt);
        const double amount = std::strtod(number.c_str(), &end);
        if (number.empty() || *end != '\0' || !std::isfinite(amount) || unit == kUnits.end())
          return inQuotes(value) + " is not a duration (e.g. 90s, 30min, 2h; a bare number is seconds)";
        if (amount < 0) return inQuotes(value) + " is a negative duration";
        value = std::to_string(amount * unit->second);
        return {};
      },
      "DURATION", "duration");
}

}  // namespace ails::app
