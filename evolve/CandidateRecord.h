#pragma once
// A candidate heuristic as the archive stores it, and where it stands.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ails::evolve {

enum class CandidateStatus {
  Generated,  // stored, not yet screened
  Invalid,    // no program that checks
  Duplicate,  // same canonical form, probe signature or search as an earlier one
  Faulty,     // faulted, or left selections short, on a probe or a run
  Rejected,   // the pre-screen vote said it would not enter
  Pending,    // to be evaluated
  EarlyStopped,
  Evaluated,
};

// The name the archive stores ("early_stopped").
const char* statusName(CandidateStatus status);
// The status stored as `name`; throws InputError naming it when there is none.
CandidateStatus statusNamed(std::string_view name);

struct CandidateRecord {
  long long id = 0;
  int generation = 0;
  int slot = 0;
  std::string op;  // O1..O4, or "seed"
  std::vector<long long> parents;
  std::string source;  // empty when the generator gave nothing valid
  std::string description;
  std::string identity;  // canonical text under a fixed name
  CandidateStatus status = CandidateStatus::Generated;
  std::string diagnostics;  // check errors or the fault that disqualified it
  std::string probe;        // behavioural signature
  long long duplicateOf = 0;
  int attempts = 0;
  std::optional<double> fitness;  // mean gap %, only for fully evaluated candidates
};

}  // namespace ails::evolve
