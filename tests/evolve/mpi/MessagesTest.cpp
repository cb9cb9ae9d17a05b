// The messages between rank 0 and the evaluator ranks, as bytes.

#include "evolve/mpi/Messages.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace ails::test {
namespace {

using namespace evolve;

TEST(MpiMessages, RoundTripAndRejectMalformedBuffers) {
  mpi::TaskMessage task{42, 7, 0x1234567890abcdefULL, true, {"candidate-42.rh", "ruin h() {\n}\n"}};
  const mpi::TaskMessage back = mpi::decodeTask(mpi::encode(task));
  EXPECT_EQ(back.candidate, 42);
  EXPECT_EQ(back.job, 7);
  EXPECT_EQ(back.programHash, task.programHash);
  EXPECT_EQ(back.source.fileName, "candidate-42.rh");
  EXPECT_EQ(back.source.text, task.source.text);

  TaskResult result{3, 5, {}};
  result.result.cost = 27591.5;
  result.result.iterationOfBest = 99;
  result.result.faults.faultedCalls = 2;
  result.result.lastFault = "candidate.rh:3:7: R2 index out of range";
  const TaskResult r = mpi::decodeResult(mpi::encode(result));
  EXPECT_EQ(r.result.cost, 27591.5);
  EXPECT_EQ(r.result.iterationOfBest, 99);
  EXPECT_EQ(r.result.faults.faultedCalls, 2);
  EXPECT_EQ(r.result.lastFault, result.result.lastFault);

  std::vector<char> bytes = mpi::encode(task);
  bytes.pop_back();
  EXPECT_THROW(mpi::decodeTask(bytes), std::runtime_error);
  bytes = mpi::encode(result);
  bytes.push_back(0);
  EXPECT_THROW(mpi::decodeResult(bytes), std::runtime_error);
  std::vector<char> huge(8, '\xff');  // a string length past the end
  EXPECT_THROW(mpi::decodeReady(huge), std::runtime_error);
}

}  // namespace
}  // namespace ails::test
