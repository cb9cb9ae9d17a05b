#pragma once
// The process's place in an MPI job. Under mpirun or srun with more than one
// rank, rank 0 runs the command line (for `ails evolve`: the coordinator) and
// every other rank is an evaluator. Without such a launcher, MPI is not
// touched at all and `ails` runs as a single process.

#include <memory>
#include <string>

namespace ails::evolve::mpi {

class Session {
 public:
  // Initialises MPI when the environment says that mpirun or srun started
  // the process; nullptr otherwise.
  static std::unique_ptr<Session> startIfLaunched(int& argc, char**& argv);
  static Session* current();  // the one started, if any
  ~Session();                 // end(0), unless it was called

  // Ends MPI for this process: rank 0 tells the evaluators still waiting to
  // end, then MPI_Finalize; but after a rank was lost, MPI_Abort with
  // `exitCode`, since MPI_Finalize waits for a rank that is stopped or cut
  // off. Returns `exitCode`.
  int end(int exitCode);

  int rank() const { return rank_; }
  int size() const { return size_; }
  int evaluatorsOnNode() const { return evaluatorsOnNode_; }  // ranks other than 0 on this node
  bool threadMultiple() const { return threadMultiple_; }     // heartbeats from a thread of their own
  const std::string& host() const { return host_; }

  // Rank 0: tells every evaluator to end (once; later calls do nothing).
  void shutdownEvaluators();
  // The evaluators were given work (else the session says they were not used).
  void markEvaluatorsUsed() { used_ = true; }
  void markRankLost() { rankLost_ = true; }

 private:
  Session() = default;
  int rank_ = 0;
  int size_ = 1;
  int evaluatorsOnNode_ = 0;
  bool threadMultiple_ = false;
  bool shutDown_ = false;
  bool used_ = false;
  bool rankLost_ = false;
  bool ended_ = false;
  std::string host_;
};

}  // namespace ails::evolve::mpi
