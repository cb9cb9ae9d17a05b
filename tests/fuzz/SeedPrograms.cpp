// Writes generated programs (tests/dsl/ProgramGenerator, seeds 0..COUNT-1) as
// DIR/generated-SEED.rh: seeds for the fuzz targets' corpora, next to the
// shipped and golden heuristics (run-fuzzer.sh).
// Usage: dsl_fuzz_seeds DIR COUNT

#include "tests/dsl/ProgramGenerator.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

int main(int argc, char** argv) {
  if (argc != 3 || std::atoi(argv[2]) <= 0) {
    std::fprintf(stderr, "usage: %s DIR COUNT\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  const int count = std::atoi(argv[2]);
  for (int seed = 0; seed < count; ++seed) {
    const std::string path = dir + "/generated-" + std::to_string(seed) + ".rh";
    std::ofstream out(path, std::ios::binary);
    out << ails::test::generateProgram(static_cast<std::uint64_t>(seed));
    if (!out) {
      std::fprintf(stderr, "%s: cannot write\n", path.c_str());
      return 2;
    }
  }
  return 0;
}
