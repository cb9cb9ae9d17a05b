#pragma once
// Fixed probe states on which a candidate is run before it is evaluated: two
// solutions of one instance, several omegas and random streams. The
// selections it makes there are its behavioural signature (two candidates
// with equal signatures are duplicates), and a fault or a short selection
// there disqualifies it at once.

#include "dsl/Frontend.h"
#include "loader/Backend.h"
#include "solver/StartingState.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace ails::evolve {

struct ProbeResult {
  std::string signature;  // hex digest of every selection, in order
  std::string fault;      // empty when every call succeeded and filled its selection
};

class ProbeSet {
 public:
  explicit ProbeSet(const solver::Instance& instance);
  ProbeResult run(const std::shared_ptr<const dsl::CheckedProgram>& program, std::int64_t fuel,
                  loader::Backend backend) const;

 private:
  std::vector<std::unique_ptr<solver::StartingState>> states_;
};

}  // namespace ails::evolve
