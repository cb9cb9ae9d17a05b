#pragma once
// Checks of command-line values that CLI11 leaves out: its integer parsing
// takes "-1" for an unsigned option as 2^64 - 1 and "010" as 8, and its
// number checks let nan through.

#include <CLI/CLI.hpp>

namespace ails::app {

// Adds to every option of `app` and of its subcommands, by the option's
// type: unsigned ones (seeds, counts) take decimal digits only, signed
// integers an optional '-' and decimal digits, floating-point ones a finite
// number. Call it once every option is added.
void checkNumericOptions(CLI::App& app);

// A number above 0 / of 0 or more, with a message that says so (CLI11's
// PositiveNumber prints its bounds as 0.000000 to 1.8e308 written out).
CLI::Validator positiveNumber();
CLI::Validator nonNegativeNumber();

// A duration in seconds, or with a unit: s, min (or m), h ("30m", "1.5h",
// "90s"); turned into seconds. A transform, for a floating-point option.
CLI::Validator durationInSeconds();

}  // namespace ails::app
