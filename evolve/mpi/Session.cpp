#include "evolve/mpi/Session.h"

#include "evolve/mpi/Messages.h"

#include <mpi.h>

#include <cstdio>
#include <cstdlib>

namespace ails::evolve::mpi {
namespace {

Session* started = nullptr;

bool launchedByMpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name)) return true;
  return false;
}

}  // namespace

std::unique_ptr<Session> Session::startIfLaunched(int& argc, char**& argv) {
  if (!launchedByMpi()) return nullptr;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_MULTIPLE, &provided);
  // Errors come back as codes (the caller decides), not as an abort of the job.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  std::unique_ptr<Session> s(new Session);
  MPI_Comm_rank(MPI_COMM_WORLD, &s->rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &s->size_);
  s->threadMultiple_ = provided >= MPI_THREAD_MULTIPLE;
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  int onNode = 0;
  MPI_Comm_size(node, &onNode);
  int coordinatorHere = s->rank_ == 0 ? 1 : 0;
  int coordinatorsOnNode = 0;
  MPI_Allreduce(&coordinatorHere, &coordinatorsOnNode, 1, MPI_INT, MPI_SUM, node);
  MPI_Comm_free(&node);
  s->evaluatorsOnNode_ = onNode - coordinatorsOnNode;
  char name[MPI_MAX_PROCESSOR_NAME];
  int length = 0;
  MPI_Get_processor_name(name, &length);
  s->host_.assign(name, static_cast<std::size_t>(length));
  started = s.get();
  return s;
}

Session* Session::current() { return started; }

void Session::shutdownEvaluators() {
  if (rank_ != 0 || shutDown_) return;
  shutDown_ = true;
  for (int r = 1; r < size_; ++r) {
    MPI_Request request;
    MPI_Isend(nullptr, 0, MPI_BYTE, r, kShutdown, MPI_COMM_WORLD, &request);
    MPI_Request_free(&request);  // a lost rank never receives it
  }
}

int Session::end(int exitCode) {
  if (ended_) return exitCode;
  ended_ = true;
  if (rank_ == 0 && size_ > 1 && !used_ && !shutDown_)
    std::fprintf(stderr, "note: only `ails evolve` uses the other %d MPI ranks; they were not used\n", size_ - 1);
  shutdownEvaluators();
  if (rankLost_) {
    std::fprintf(stderr,
                 "note: a rank was lost during the run: ending the MPI job with MPI_Abort (exit code %d), "
                 "as MPI_Finalize would wait for it\n",
                 exitCode);
    std::fflush(nullptr);
    MPI_Abort(MPI_COMM_WORLD, exitCode);
  }
  MPI_Finalize();
  started = nullptr;
  return exitCode;
}

Session::~Session() { end(0); }

}  // namespace ails::evolve::mpi
