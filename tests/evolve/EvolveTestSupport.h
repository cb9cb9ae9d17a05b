#pragma once
// Helpers for the tests that run `ails evolve` as a process (alone or under
// mpirun) and compare the archives they leave.

#include "evolve/Archive.h"

#include <sys/types.h>
#include <string>
#include <vector>

namespace ails::test {

// A path in this test process's own temporary folder, with no archive there.
std::string freshPath(const std::string& name);
// `ails evolve` on a small run writing `archive`: the two bundled instances, population 4,
// 2 generations, 2 offspring per operator, `iterations` per evaluation run.
std::vector<std::string> smallEvolveCommand(const std::string& archive, int iterations);
// What a run decided, without its timings.
std::string fingerprint(const evolve::Archive& archive);
// Starts a program (output to /dev/null) and waits for it: the wait status.
pid_t spawn(const std::vector<std::string>& args);
int waitFor(pid_t pid);
// Waits until the archive at `path` holds at least `runs` evaluation runs (at most `seconds`).
std::size_t waitForRuns(const std::string& path, std::size_t runs, double seconds);

// Every run in `before` (an archive before a kill) is in `after` (the same
// archive resumed) unchanged, not made again; unless the uninterrupted run
// `reference` has no such run either: one made ahead of a verdict that did
// not need it, which the verdict drops.
void expectKeptAsTheyWere(const std::vector<evolve::EvaluationRecord>& before,
                          const std::vector<evolve::EvaluationRecord>& after,
                          const std::vector<evolve::EvaluationRecord>& reference);

}  // namespace ails::test
