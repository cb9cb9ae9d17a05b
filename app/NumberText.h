#pragma once
// A number as printf's `pattern` ("%.3f", say) prints it: the pictures' and the HTML report's figures.

#include <cstdio>
#include <string>

namespace ails::app {

inline std::string formatted(double value, const char* pattern) {
  char buf[64];
  std::snprintf(buf, sizeof buf, pattern, value);
  return buf;
}

}  // namespace ails::app
