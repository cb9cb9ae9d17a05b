#pragma once
// How a fuzz target reports a finding: what went wrong and the input that
// shows it on stderr, then abort() so that libFuzzer saves the input as a crash.

#include <string>

namespace ails::test {

[[noreturn]] void finding(const std::string& what, const std::string& detail);

}  // namespace ails::test
