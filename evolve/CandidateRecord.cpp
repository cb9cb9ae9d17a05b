#include "evolve/CandidateRecord.h"

#include "solver/InputError.h"

#include <array>
#include <stdexcept>
#include <utility>

namespace ails::evolve {
namespace {

// Archives on disk hold these names: changing one makes older archives unreadable.
constexpr std::array<std::pair<CandidateStatus, const char*>, 8> kStoredNames{{
    {CandidateStatus::Generated, "generated"},
    {CandidateStatus::Invalid, "invalid"},
    {CandidateStatus::Duplicate, "duplicate"},
    {CandidateStatus::Faulty, "faulty"},
    {CandidateStatus::Rejected, "rejected"},
    {CandidateStatus::Pending, "pending"},
    {CandidateStatus::EarlyStopped, "early_stopped"},
    {CandidateStatus::Evaluated, "evaluated"},
}};

}  // namespace

const char* statusName(CandidateStatus status) {
  for (const auto& [s, name] : kStoredNames)
    if (s == status) return name;
  throw std::logic_error("a candidate status without a stored name");
}

CandidateStatus statusNamed(std::string_view name) {
  for (const auto& [status, n] : kStoredNames)
    if (name == n) return status;
  throw solver::InputError("unknown candidate status '" + std::string(name) + "'");
}

}  // namespace ails::evolve
