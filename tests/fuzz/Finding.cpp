#include "tests/fuzz/Finding.h"

#include <cstdio>
#include <cstdlib>

namespace ails::test {

void finding(const std::string& what, const std::string& detail) {
  std::fprintf(stderr, "FINDING: %s\n---\n%s\n---\n", what.c_str(), detail.c_str());
  std::abort();
}

}  // namespace ails::test
