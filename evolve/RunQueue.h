#pragma once
// Which run of which candidate goes to the next free slot. A run the verdict
// certainly needs (the next one in its candidate's order, or one of the
// first instance's seeds) goes before a run made ahead of the verdict, which
// may be wasted if the candidate stops early; among equals, the largest
// instance first, so that the long runs do not come last; then candidate
// order. The policy decides only how fast a generation ends, never what it
// finds: the judges use the runs in job order.

#include "evolve/CandidateJudge.h"
#include "evolve/JobRunner.h"

#include <memory>
#include <optional>
#include <vector>

namespace ails::evolve {

class RunQueue {
 public:
  explicit RunQueue(const TrainingSet& training);

  // The judge already holds the runs the archive has; they are not handed out.
  void add(CandidateJudge judge, std::uint64_t programHash, std::shared_ptr<const CandidateSource> source);
  std::optional<EvaluationTask> next();
  void handBack(const EvaluationTask& task);  // a lost run, to be handed out again
  CandidateJudge* judge(long long candidate);

 private:
  struct Entry {
    CandidateJudge judge;
    std::uint64_t programHash;
    std::shared_ptr<const CandidateSource> source;
    std::vector<char> handedOut;
    int firstNotHandedOut = 0;
  };
  int firstNotHandedOut(Entry& e) const;

  const TrainingSet& training_;
  int certainRuns_;  // runs every candidate needs: the first instance's seeds
  std::vector<Entry> entries_;
};

}  // namespace ails::evolve
