#pragma once
// What the coordinator (rank 0) and the evaluator ranks send each other, and
// its encoding: little fixed-width fields and length-prefixed strings in an
// MPI_BYTE buffer. A message that ends early, or has bytes left over, is an
// error: ranks of different builds must not misread each other.

#include "evolve/Evaluator.h"
#include "evolve/JobRunner.h"

#include <cstdint>
#include <string>
#include <vector>

namespace ails::evolve::mpi {

enum Tag : int {
  kConfig = 1,     // 0 -> evaluator: the run's configuration
  kReady = 2,      // evaluator -> 0: loaded the training set (or could not)
  kTask = 3,       // 0 -> evaluator: a run to make
  kResult = 4,     // evaluator -> 0: a run made
  kHeartbeat = 5,  // both ways, when nothing else was sent for a while
  kShutdown = 6,   // 0 -> evaluator: end
};

// The run's configuration (EvolveConfig JSON) and a hash of each training
// instance's file, so that a node with other files says so.
struct ConfigMessage {
  std::string configJson;
  std::vector<std::uint64_t> instanceHashes;
  int threads = 0;  // per evaluator; 0: its share of its node's cores
  double heartbeatSeconds = 2;
  double timeoutSeconds = 60;  // silence after which the other side is taken as lost
};

struct ReadyMessage {
  int threads = 0;
  std::string host;
  std::string error;  // why it cannot evaluate; empty when it can
};

// The source goes to a rank with the first of its candidate's runs only.
struct TaskMessage {
  long long candidate = 0;
  int job = 0;
  std::uint64_t programHash = 0;
  bool hasSource = false;
  CandidateSource source;
};

std::vector<char> encode(const ConfigMessage& m);
std::vector<char> encode(const ReadyMessage& m);
std::vector<char> encode(const TaskMessage& m);
std::vector<char> encode(const TaskResult& m);

// Each throws std::runtime_error on a malformed buffer.
ConfigMessage decodeConfig(const std::vector<char>& bytes);
ReadyMessage decodeReady(const std::vector<char>& bytes);
TaskMessage decodeTask(const std::vector<char>& bytes);
TaskResult decodeResult(const std::vector<char>& bytes);

// FNV-1a of a file's bytes; throws InputError when it cannot be read.
std::uint64_t fileHash(const std::string& path);

}  // namespace ails::evolve::mpi
