#include "evolve/Archive.h"

#include "solver/InputError.h"

#include <sqlite3.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace ails::evolve {
namespace {

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS candidates(
  id INTEGER PRIMARY KEY, generation INTEGER NOT NULL, slot INTEGER NOT NULL, operator TEXT NOT NULL,
  parents TEXT NOT NULL, source TEXT NOT NULL, description TEXT NOT NULL, identity TEXT NOT NULL,
  status TEXT NOT NULL, diagnostics TEXT NOT NULL, probe TEXT NOT NULL, duplicate_of INTEGER NOT NULL,
  attempts INTEGER NOT NULL, fitness REAL, UNIQUE(generation, slot));
CREATE INDEX IF NOT EXISTS candidates_identity ON candidates(identity);
CREATE TABLE IF NOT EXISTS evaluations(
  candidate INTEGER NOT NULL REFERENCES candidates(id), job INTEGER NOT NULL, instance TEXT NOT NULL,
  seed INTEGER NOT NULL, cost REAL NOT NULL, gap REAL NOT NULL, iterations INTEGER NOT NULL, iteration_of_best INTEGER NOT NULL,
  seconds REAL NOT NULL, cpu_seconds REAL NOT NULL, calls INTEGER NOT NULL, faulted_calls INTEGER NOT NULL,
  underfilled INTEGER NOT NULL, invalid_ids INTEGER NOT NULL, last_fault TEXT NOT NULL, error TEXT NOT NULL,
  PRIMARY KEY(candidate, job));
CREATE TABLE IF NOT EXISTS llm_calls(
  id INTEGER PRIMARY KEY, generation INTEGER NOT NULL, slot INTEGER NOT NULL, purpose TEXT NOT NULL,
  turn INTEGER NOT NULL, request TEXT NOT NULL, answer TEXT NOT NULL, prompt_tokens INTEGER NOT NULL,
  completion_tokens INTEGER NOT NULL, seconds REAL NOT NULL, error TEXT NOT NULL, finish_reason TEXT NOT NULL DEFAULT '');
CREATE TABLE IF NOT EXISTS prescreen(
  candidate INTEGER PRIMARY KEY REFERENCES candidates(id), votes_yes INTEGER NOT NULL, votes INTEGER NOT NULL,
  evaluate INTEGER NOT NULL, audited INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS population(
  generation INTEGER NOT NULL, rank INTEGER NOT NULL, candidate INTEGER NOT NULL, PRIMARY KEY(generation, rank));
)sql";

// Added after the first archives were made: created on open too.
constexpr const char* kValidationSchema = R"sql(
CREATE TABLE IF NOT EXISTS validation_runs(
  candidate INTEGER NOT NULL REFERENCES candidates(id), instance TEXT NOT NULL, seed INTEGER NOT NULL,
  iterations INTEGER NOT NULL, cost REAL NOT NULL, gap REAL NOT NULL, seconds REAL NOT NULL, cpu_seconds REAL NOT NULL,
  error TEXT NOT NULL, PRIMARY KEY(candidate, instance, seed, iterations));
)sql";

// A prepared statement bound and stepped in one place.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK) fail("prepare");
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int i, long long v) { return check(sqlite3_bind_int64(stmt_, i, v)); }
  Statement& bind(int i, double v) { return check(sqlite3_bind_double(stmt_, i, v)); }
  Statement& bind(int i, const std::string& v) {
    return check(sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT));
  }
  Statement& bind(int i, std::optional<double> v) { return v ? bind(i, *v) : check(sqlite3_bind_null(stmt_, i)); }

  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc != SQLITE_DONE) fail("step");
    return false;
  }

  long long integer(int i) const { return sqlite3_column_int64(stmt_, i); }
  double real(int i) const { return sqlite3_column_double(stmt_, i); }
  bool isNull(int i) const { return sqlite3_column_type(stmt_, i) == SQLITE_NULL; }
  std::string text(int i) const {
    const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, i));
    return p ? std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(stmt_, i))) : std::string();
  }

 private:
  Statement& check(int rc) {
    if (rc != SQLITE_OK) fail("bind");
    return *this;
  }
  [[noreturn]] void fail(const char* what) const {
    throw std::runtime_error(std::string("archive ") + what + ": " + sqlite3_errmsg(db_));
  }
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

// `name`: a path or a file: URI; `path`: the archive's path, for the message.
sqlite3* openDatabase(const std::string& name, int flags, const std::string& path) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(name.c_str(), &db, flags, nullptr) != SQLITE_OK) {
    const std::string message = db ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    throw solver::InputError(path + ": cannot open the archive: " + message);
  }
  sqlite3_busy_timeout(db, 10000);
  return db;
}

// A file: URI for sqlite3_open_v2 (the characters a URI gives a meaning to, escaped).
std::string fileUri(const std::string& path, const std::string& query) {
  std::string uri = "file:";
  for (const unsigned char c : path) {
    if (c == '%' || c == '?' || c == '#' || c < 0x20 || c >= 0x7f) {
      char escaped[4];
      std::snprintf(escaped, sizeof escaped, "%%%02X", c);
      uri += escaped;
    } else {
      uri += static_cast<char>(c);
    }
  }
  return uri + "?" + query;
}

std::string parentsJson(const std::vector<long long>& parents) { return nlohmann::json(parents).dump(); }

CandidateRecord readCandidate(const Statement& s) {
  CandidateRecord r;
  r.id = s.integer(0);
  r.generation = static_cast<int>(s.integer(1));
  r.slot = static_cast<int>(s.integer(2));
  r.op = s.text(3);
  r.parents = nlohmann::json::parse(s.text(4)).get<std::vector<long long>>();
  r.source = s.text(5);
  r.description = s.text(6);
  r.identity = s.text(7);
  r.status = statusNamed(s.text(8));
  r.diagnostics = s.text(9);
  r.probe = s.text(10);
  r.duplicateOf = s.integer(11);
  r.attempts = static_cast<int>(s.integer(12));
  if (!s.isNull(13)) r.fitness = s.real(13);
  return r;
}

constexpr const char* kCandidateColumns =
    "id, generation, slot, operator, parents, source, description, identity, status, diagnostics, probe, "
    "duplicate_of, attempts, fitness";

EvaluationRecord readEvaluation(const Statement& s) {
  EvaluationRecord r;
  r.candidate = s.integer(0);
  r.job = static_cast<int>(s.integer(1));
  r.instance = s.text(2);
  r.seed = static_cast<std::uint64_t>(s.integer(3));
  r.result.cost = s.real(4);
  r.result.gap = s.real(5);
  r.result.iterations = s.integer(6);
  r.result.iterationOfBest = s.integer(7);
  r.result.seconds = s.real(8);
  r.result.cpuSeconds = s.real(9);
  r.result.faults.calls = s.integer(10);
  r.result.faults.faultedCalls = s.integer(11);
  r.result.faults.underfilled = s.integer(12);
  r.result.faults.invalidIds = s.integer(13);
  r.result.lastFault = s.text(14);
  r.result.error = s.text(15);
  return r;
}

constexpr const char* kEvaluationColumns =
    "candidate, job, instance, seed, cost, gap, iterations, iteration_of_best, seconds, cpu_seconds, calls, "
    "faulted_calls, "
    "underfilled, invalid_ids, last_fault, error";

// The fields a screened or judged candidate changes.
void writeCandidateUpdate(sqlite3* db, const CandidateRecord& r) {
  Statement s(
      db, "UPDATE candidates SET status = ?, diagnostics = ?, probe = ?, duplicate_of = ?, fitness = ? WHERE id = ?");
  s.bind(1, statusName(r.status)).bind(2, r.diagnostics).bind(3, r.probe).bind(4, r.duplicateOf).bind(5, r.fitness);
  s.bind(6, r.id);
  s.step();
}

}  // namespace

Archive::Archive(std::string path, sqlite3* db) : path_(std::move(path)), db_(db) {}

Archive::Archive(Archive&& other) noexcept
    : path_(std::move(other.path_)),
      db_(other.db_),
      hasFinishReason_(other.hasFinishReason_),
      hasValidationRuns_(other.hasValidationRuns_) {
  other.db_ = nullptr;
}

Archive::~Archive() {
  if (db_) sqlite3_close(db_);
}

void Archive::exec(const std::string& sql) const {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error ? error : "unknown error";
    sqlite3_free(error);
    throw std::runtime_error("archive: " + message);
  }
}

Archive Archive::create(const std::string& path, const std::string& configJson) {
  if (std::filesystem::exists(path) && std::filesystem::file_size(path) > 0)
    throw solver::InputError(path +
                             ": an archive is already there (use --resume to continue it, or another --archive)");
  Archive archive(path, openDatabase(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX, path));
  archive.exec("PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;");
  archive.exec(kSchema);
  archive.exec(kValidationSchema);
  Statement(archive.db_, "INSERT INTO meta(key, value) VALUES('config', ?)").bind(1, configJson).step();
  Statement(archive.db_, "INSERT INTO meta(key, value) VALUES('schema', '1')").step();
  return archive;
}

Archive Archive::open(const std::string& path) {
  if (!std::filesystem::exists(path)) throw solver::InputError(path + ": no archive there");
  Archive archive(path, openDatabase(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_FULLMUTEX, path));
  try {
    archive.exec("PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;");
    if (archive.hasTable("meta") && archive.hasTable("candidates")) {
      archive.exec(kValidationSchema);
      if (!archive.hasColumn("llm_calls", "finish_reason"))
        archive.exec("ALTER TABLE llm_calls ADD COLUMN finish_reason TEXT NOT NULL DEFAULT ''");
      return archive;
    }
  } catch (const std::runtime_error& e) {
    throw solver::InputError(path + ": not an ails evolve archive (" + e.what() + ")");
  }
  throw solver::InputError(path + ": not an ails evolve archive");
}

Archive Archive::openReadOnly(const std::string& path) {
  namespace fs = std::filesystem;
  if (!fs::exists(path)) throw solver::InputError(path + ": no archive there");
  const bool hasWal = fs::exists(path + "-wal");
  // Without a -wal file every record is in the file itself: immutable reads it
  // without locks or side files. With one, the records in it are read too.
  const std::string uri = fileUri(path, hasWal ? "mode=ro" : "mode=ro&immutable=1");
  Archive archive(path, openDatabase(uri, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI | SQLITE_OPEN_FULLMUTEX, path));
  try {
    if (archive.hasTable("meta") && archive.hasTable("candidates")) {
      archive.hasValidationRuns_ = archive.hasTable("validation_runs");
      archive.hasFinishReason_ = archive.hasColumn("llm_calls", "finish_reason");
      return archive;
    }
  } catch (const std::runtime_error& e) {
    std::string why = e.what();
    if (hasWal && !fs::exists(path + "-shm"))
      why += "; " + path + "-wal holds records of a run that is under way or was stopped, and reading them needs " +
             path +
             "-shm, which SQLite cannot make here: copy the archive with its -wal file to a writable folder "
             "and read it there, or, where its folder is writable, merge the -wal file into it with `sqlite3 " +
             path + " 'PRAGMA wal_checkpoint(TRUNCATE)'`";
    throw solver::InputError(path + ": cannot read the archive (" + why + ")");
  }
  throw solver::InputError(path + ": not an ails evolve archive");
}

bool Archive::hasTable(const char* name) const {
  Statement s(db_, "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = ?");
  s.bind(1, std::string(name));
  s.step();
  return s.integer(0) > 0;
}

bool Archive::hasColumn(const char* table, const char* column) const {
  Statement s(db_, (std::string("SELECT count(*) FROM pragma_table_info('") + table + "') WHERE name = ?").c_str());
  s.bind(1, std::string(column));
  s.step();
  return s.integer(0) > 0;
}

std::string Archive::config() const {
  std::lock_guard lock(mutex_);
  Statement s(db_, "SELECT value FROM meta WHERE key = 'config'");
  if (!s.step()) throw solver::InputError(path_ + ": the archive has no configuration");
  return s.text(0);
}

void Archive::replaceConfig(const std::string& configJson) {
  std::lock_guard lock(mutex_);
  Statement(db_, "UPDATE meta SET value = ? WHERE key = 'config'").bind(1, configJson).step();
}

long long Archive::insertCandidate(const CandidateRecord& r) {
  std::lock_guard lock(mutex_);
  Statement s(db_,
              "INSERT INTO candidates(generation, slot, operator, parents, source, description, identity, status, "
              "diagnostics, probe, duplicate_of, attempts, fitness) VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?)");
  s.bind(1, static_cast<long long>(r.generation)).bind(2, static_cast<long long>(r.slot)).bind(3, r.op);
  s.bind(4, parentsJson(r.parents)).bind(5, r.source).bind(6, r.description).bind(7, r.identity);
  s.bind(8, statusName(r.status)).bind(9, r.diagnostics).bind(10, r.probe).bind(11, r.duplicateOf);
  s.bind(12, static_cast<long long>(r.attempts)).bind(13, r.fitness);
  s.step();
  return sqlite3_last_insert_rowid(db_);
}

void Archive::updateCandidate(const CandidateRecord& r) {
  std::lock_guard lock(mutex_);
  writeCandidateUpdate(db_, r);
}

void Archive::settleCandidate(const CandidateRecord& r, int keptRuns) {
  std::lock_guard lock(mutex_);
  exec("BEGIN IMMEDIATE");
  try {
    writeCandidateUpdate(db_, r);
    Statement trim(db_, "DELETE FROM evaluations WHERE candidate = ? AND job >= ?");
    trim.bind(1, r.id).bind(2, static_cast<long long>(keptRuns));
    trim.step();
    exec("COMMIT");
  } catch (...) {
    exec("ROLLBACK");
    throw;
  }
}

std::optional<CandidateRecord> Archive::candidate(int generation, int slot) const {
  std::lock_guard lock(mutex_);
  Statement s(
      db_, (std::string("SELECT ") + kCandidateColumns + " FROM candidates WHERE generation = ? AND slot = ?").c_str());
  s.bind(1, static_cast<long long>(generation)).bind(2, static_cast<long long>(slot));
  if (!s.step()) return std::nullopt;
  return readCandidate(s);
}

std::vector<CandidateRecord> Archive::candidates() const {
  std::lock_guard lock(mutex_);
  Statement s(db_, (std::string("SELECT ") + kCandidateColumns + " FROM candidates ORDER BY id").c_str());
  std::vector<CandidateRecord> out;
  while (s.step()) out.push_back(readCandidate(s));
  return out;
}

ArchiveTotals Archive::totals() const {
  std::lock_guard lock(mutex_);
  ArchiveTotals t;
  Statement c(db_, "SELECT count(*), sum(status NOT IN (?, ?)), min(fitness) FROM candidates");
  c.bind(1, statusName(CandidateStatus::Generated)).bind(2, statusName(CandidateStatus::Pending));
  c.step();
  t.candidates = static_cast<int>(c.integer(0));
  t.settled = static_cast<int>(c.integer(1));
  if (!c.isNull(2)) t.bestFitness = c.real(2);
  Statement e(db_, "SELECT coalesce(sum(cpu_seconds), 0) FROM evaluations");
  e.step();
  t.cpuSeconds = e.real(0);
  return t;
}

void Archive::insertEvaluation(const EvaluationRecord& r) {
  std::lock_guard lock(mutex_);
  Statement s(
      db_, (std::string("INSERT INTO evaluations(") + kEvaluationColumns + ") VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)")
               .c_str());
  const JobResult& j = r.result;
  s.bind(1, r.candidate)
      .bind(2, static_cast<long long>(r.job))
      .bind(3, r.instance)
      .bind(4, static_cast<long long>(r.seed));
  s.bind(5, j.cost)
      .bind(6, j.gap)
      .bind(7, j.iterations)
      .bind(8, j.iterationOfBest)
      .bind(9, j.seconds)
      .bind(10, j.cpuSeconds);
  s.bind(11, j.faults.calls)
      .bind(12, j.faults.faultedCalls)
      .bind(13, j.faults.underfilled)
      .bind(14, j.faults.invalidIds);
  s.bind(15, j.lastFault).bind(16, j.error);
  s.step();
}

std::vector<EvaluationRecord> Archive::evaluations(long long candidate) const {
  std::lock_guard lock(mutex_);
  Statement s(
      db_,
      (std::string("SELECT ") + kEvaluationColumns + " FROM evaluations WHERE candidate = ? ORDER BY job").c_str());
  s.bind(1, candidate);
  std::vector<EvaluationRecord> out;
  while (s.step()) out.push_back(readEvaluation(s));
  return out;
}

std::vector<EvaluationRecord> Archive::allEvaluations() const {
  std::lock_guard lock(mutex_);
  Statement s(db_, (std::string("SELECT ") + kEvaluationColumns + " FROM evaluations ORDER BY candidate, job").c_str());
  std::vector<EvaluationRecord> out;
  while (s.step()) out.push_back(readEvaluation(s));
  return out;
}

void Archive::insertValidationRun(const ValidationRunRecord& r) {
  std::lock_guard lock(mutex_);
  Statement s(db_,
              "INSERT OR REPLACE INTO validation_runs(candidate, instance, seed, iterations, cost, gap, seconds, "
              "cpu_seconds, error) VALUES(?,?,?,?,?,?,?,?,?)");
  s.bind(1, r.candidate).bind(2, r.instance).bind(3, static_cast<long long>(r.seed)).bind(4, r.iterations);
  s.bind(5, r.cost).bind(6, r.gap).bind(7, r.seconds).bind(8, r.cpuSeconds).bind(9, r.error);
  s.step();
}

std::vector<ValidationRunRecord> Archive::validationRuns() const {
  std::lock_guard lock(mutex_);
  if (!hasValidationRuns_) return {};
  Statement s(db_,
              "SELECT candidate, instance, seed, iterations, cost, gap, seconds, cpu_seconds, error FROM "
              "validation_runs ORDER BY candidate, instance, seed, iterations");
  std::vector<ValidationRunRecord> out;
  while (s.step())
    out.push_back({s.integer(0), s.text(1), static_cast<std::uint64_t>(s.integer(2)), s.integer(3), s.real(4),
                   s.real(5), s.real(6), s.real(7), s.text(8)});
  return out;
}

void Archive::setMeta(const std::string& key, const std::string& value) {
  std::lock_guard lock(mutex_);
  Statement(db_, "INSERT OR REPLACE INTO meta(key, value) VALUES(?, ?)").bind(1, key).bind(2, value).step();
}

std::optional<std::string> Archive::meta(const std::string& key) const {
  std::lock_guard lock(mutex_);
  Statement s(db_, "SELECT value FROM meta WHERE key = ?");
  s.bind(1, key);
  if (!s.step()) return std::nullopt;
  return s.text(0);
}

void Archive::insertLlmCall(const LlmCallRecord& r) {
  std::lock_guard lock(mutex_);
  Statement s(
      db_,
      "INSERT INTO llm_calls(generation, slot, purpose, turn, request, answer, prompt_tokens, completion_tokens, "
      "seconds, error, finish_reason) VALUES(?,?,?,?,?,?,?,?,?,?,?)");
  s.bind(1, static_cast<long long>(r.generation)).bind(2, static_cast<long long>(r.slot)).bind(3, r.purpose);
  s.bind(4, static_cast<long long>(r.turn)).bind(5, r.request).bind(6, r.answer).bind(7, r.promptTokens);
  s.bind(8, r.completionTokens).bind(9, r.seconds).bind(10, r.error).bind(11, r.finishReason);
  s.step();
}

std::vector<LlmCallRecord> Archive::llmCalls() const {
  std::lock_guard lock(mutex_);
  const std::string finishReason = hasFinishReason_ ? "finish_reason" : "''";
  Statement s(db_, ("SELECT generation, slot, purpose, turn, request, answer, prompt_tokens, completion_tokens, "
                    "seconds, error, " +
                    finishReason + " FROM llm_calls ORDER BY id")
                       .c_str());
  std::vector<LlmCallRecord> out;
  while (s.step()) {
    LlmCallRecord r;
    r.generation = static_cast<int>(s.integer(0));
    r.slot = static_cast<int>(s.integer(1));
    r.purpose = s.text(2);
    r.turn = static_cast<int>(s.integer(3));
    r.request = s.text(4);
    r.answer = s.text(5);
    r.promptTokens = s.integer(6);
    r.completionTokens = s.integer(7);
    r.seconds = s.real(8);
    r.error = s.text(9);
    r.finishReason = s.text(10);
    out.push_back(std::move(r));
  }
  return out;
}

void Archive::recordPrescreen(const PrescreenRecord& r) {
  std::lock_guard lock(mutex_);
  Statement s(db_,
              "INSERT OR REPLACE INTO prescreen(candidate, votes_yes, votes, evaluate, audited) VALUES(?,?,?,?,?)");
  s.bind(1, r.candidate).bind(2, static_cast<long long>(r.votesYes)).bind(3, static_cast<long long>(r.votes));
  s.bind(4, static_cast<long long>(r.evaluate)).bind(5, static_cast<long long>(r.audited));
  s.step();
}

std::vector<PrescreenRecord> Archive::prescreens() const {
  std::lock_guard lock(mutex_);
  Statement s(db_, "SELECT candidate, votes_yes, votes, evaluate, audited FROM prescreen ORDER BY candidate");
  std::vector<PrescreenRecord> out;
  while (s.step())
    out.push_back({s.integer(0), static_cast<int>(s.integer(1)), static_cast<int>(s.integer(2)), s.integer(3) != 0,
                   s.integer(4) != 0});
  return out;
}

void Archive::savePopulation(int generation, const std::vector<long long>& members) {
  std::lock_guard lock(mutex_);
  exec("BEGIN IMMEDIATE");
  try {
    for (std::size_t rank = 0; rank < members.size(); ++rank) {
      Statement s(db_, "INSERT OR REPLACE INTO population(generation, rank, candidate) VALUES(?,?,?)");
      s.bind(1, static_cast<long long>(generation)).bind(2, static_cast<long long>(rank)).bind(3, members[rank]);
      s.step();
    }
    exec("COMMIT");
  } catch (...) {
    exec("ROLLBACK");
    throw;
  }
}

std::optional<std::vector<long long>> Archive::population(int generation) const {
  std::lock_guard lock(mutex_);
  Statement s(db_, "SELECT candidate FROM population WHERE generation = ? ORDER BY rank");
  s.bind(1, static_cast<long long>(generation));
  std::vector<long long> out;
  while (s.step()) out.push_back(s.integer(0));
  if (out.empty()) return std::nullopt;
  return out;
}

}  // namespace ails::evolve
