#pragma once
// The run's archive: one SQLite file (WAL journal) holding the configuration,
// every LLM exchange, every candidate with its parents, operator, source and
// diagnostics, every evaluation run, the pre-screen votes, each generation's
// population, and the validation stage's runs and summary. Each record is committed when it is made, so a
// run killed at any moment resumes from what is there. Thread-safe.

#include "evolve/CandidateRecord.h"
#include "evolve/Evaluator.h"

#include <mutex>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;

namespace ails::evolve {

struct EvaluationRecord {
  long long candidate = 0;
  int job = 0;
  std::string instance;
  std::uint64_t seed = 0;
  JobResult result;
};

// Counts for the progress line, computed by the database.
struct ArchiveTotals {
  int candidates = 0;
  int settled = 0;  // neither generated nor pending
  std::optional<double> bestFitness;
  double cpuSeconds = 0;  // of every evaluation run
};

struct LlmCallRecord {
  int generation = 0;
  int slot = 0;
  std::string purpose;  // generate, repair, vote
  int turn = 0;
  std::string request;  // the JSON body sent
  std::string answer;   // the assistant's text
  long long promptTokens = 0;
  long long completionTokens = 0;
  double seconds = 0;
  std::string error;
  std::string finishReason;  // the server's; "length": cut off at the token limit
};

// A run of the validation stage (evolve/Validation.h): a candidate on a
// validation instance and seed, with an iteration budget scaled to its size.
struct ValidationRunRecord {
  long long candidate = 0;
  std::string instance;
  std::uint64_t seed = 0;
  long long iterations = 0;
  double cost = 0;
  double gap = 0;  // %
  double seconds = 0;
  double cpuSeconds = 0;
  std::string error;  // a fault or a rejected solution
};

struct PrescreenRecord {
  long long candidate = 0;
  int votesYes = 0;
  int votes = 0;
  bool evaluate = true;  // the decision
  bool audited = false;  // evaluated although the vote said no, to measure precision
};

class Archive {
 public:
  // Creates a new archive; throws InputError when `path` already holds one.
  static Archive create(const std::string& path, const std::string& configJson);
  // Opens an existing archive; throws InputError when there is none.
  static Archive open(const std::string& path);
  // Opens an existing archive to read it only: nothing is written, no journal
  // mode is set, and no -wal or -shm file is made (an archive without a -wal
  // file is opened immutable; one with a -wal file is read through it, which
  // needs its -shm file, or a folder where SQLite can make it).
  static Archive openReadOnly(const std::string& path);
  Archive(Archive&& other) noexcept;
  Archive& operator=(Archive&&) = delete;
  ~Archive();

  const std::string& path() const { return path_; }
  std::string config() const;
  void replaceConfig(const std::string& configJson);

  long long insertCandidate(const CandidateRecord& record);
  void updateCandidate(const CandidateRecord& record);  // status, diagnostics, probe, duplicateOf, fitness
  // updateCandidate, and in the same transaction drops the candidate's runs
  // from job `keptRuns` on: runs made ahead of the verdict that it did not use.
  void settleCandidate(const CandidateRecord& record, int keptRuns);
  std::optional<CandidateRecord> candidate(int generation, int slot) const;
  std::vector<CandidateRecord> candidates() const;  // in id order
  ArchiveTotals totals() const;

  void insertEvaluation(const EvaluationRecord& record);
  std::vector<EvaluationRecord> evaluations(long long candidate) const;  // in job order
  std::vector<EvaluationRecord> allEvaluations() const;

  void insertLlmCall(const LlmCallRecord& record);
  std::vector<LlmCallRecord> llmCalls() const;

  void recordPrescreen(const PrescreenRecord& record);
  std::vector<PrescreenRecord> prescreens() const;

  // A run replaces one of the same candidate, instance, seed and budget.
  void insertValidationRun(const ValidationRunRecord& record);
  std::vector<ValidationRunRecord> validationRuns() const;

  // Other records by key (the validation's summary), as text.
  void setMeta(const std::string& key, const std::string& value);
  std::optional<std::string> meta(const std::string& key) const;

  void savePopulation(int generation, const std::vector<long long>& members);
  std::optional<std::vector<long long>> population(int generation) const;

 private:
  Archive(std::string path, sqlite3* db);
  void exec(const std::string& sql) const;
  bool hasTable(const char* name) const;
  bool hasColumn(const char* table, const char* column) const;

  std::string path_;
  sqlite3* db_;
  bool hasFinishReason_ = true;  // archives from before it lack llm_calls.finish_reason
  bool hasValidationRuns_ = true;
  mutable std::mutex mutex_;
};

}  // namespace ails::evolve
