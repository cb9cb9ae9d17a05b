#include "app/RunRecord.h"

namespace ails::app {
namespace {

constexpr RunStatus kStatuses[] = {RunStatus::Ok, RunStatus::Infeasible, RunStatus::Failed, RunStatus::TimedOut,
                                   RunStatus::NoSolution};

}  // namespace

const char* statusName(RunStatus status) {
  switch (status) {
    case RunStatus::Ok: return "ok";
    case RunStatus::Infeasible: return "infeasible";
    case RunStatus::Failed: return "failed";
    case RunStatus::TimedOut: return "timeout";
    case RunStatus::NoSolution: return "no-solution";
  }
  return "?";
}

std::optional<RunStatus> parseStatus(const std::string& name) {
  for (RunStatus s : kStatuses)
    if (name == statusName(s)) return s;
  return std::nullopt;
}

}  // namespace ails::app
