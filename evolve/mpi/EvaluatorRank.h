#pragma once
// An evaluator rank's whole life: wait for the configuration, load the
// training instances, then make the runs rank 0 sends on all its threads
// (LocalRunner) until told to end. It ends by itself, too, when rank 0 has
// sent nothing (not even a heartbeat) for the timeout.

#include "evolve/mpi/Session.h"

namespace ails::evolve::mpi {

int runEvaluatorRank(Session& session);  // the process's exit code

}  // namespace ails::evolve::mpi
