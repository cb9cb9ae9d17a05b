// Candidate statuses as the archive stores them: fixed names, so that older
// archives open and resume, and an unknown name is an error, not a crash.

#include "evolve/Archive.h"
#include "solver/InputError.h"
#include "tests/evolve/EvolveTestSupport.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>

namespace ails::test {
namespace {

using namespace evolve;

TEST(CandidateStatus, StoredNamesAreTheArchiveFormatBothWays) {
  const std::vector<std::pair<CandidateStatus, std::string>> stored{
      {CandidateStatus::Generated, "generated"},        {CandidateStatus::Invalid, "invalid"},
      {CandidateStatus::Duplicate, "duplicate"},        {CandidateStatus::Faulty, "faulty"},
      {CandidateStatus::Rejected, "rejected"},          {CandidateStatus::Pending, "pending"},
      {CandidateStatus::EarlyStopped, "early_stopped"}, {CandidateStatus::Evaluated, "evaluated"},
  };
  for (const auto& [status, name] : stored) {
    EXPECT_EQ(statusName(status), name);
    EXPECT_EQ(statusNamed(name), status) << name;
  }
}

TEST(CandidateStatus, AnUnknownNameIsAnErrorNamingIt) {
  try {
    statusNamed("half_done");
    FAIL() << "no error";
  } catch (const solver::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'half_done'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(statusNamed("Evaluated"), solver::InputError);
  EXPECT_THROW(statusNamed(""), solver::InputError);
}

TEST(CandidateStatus, AnArchiveWithAnUnknownStatusIsAnErrorNamingIt) {
  const std::string path = freshPath("unknown-status.sqlite");
  {
    Archive archive = Archive::create(path, "{}");
    CandidateRecord r;
    r.source = "ruin h() {\n}\n";
    archive.insertCandidate(r);
  }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "UPDATE candidates SET status = 'half_done'", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);

  const Archive archive = Archive::open(path);
  try {
    archive.candidates();
    FAIL() << "no error";
  } catch (const solver::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'half_done'"), std::string::npos) << e.what();
  }
}

// The archive of the documented run, written with the string statuses of old.
TEST(CandidateStatus, TheDocumentedArchiveStillReads) {
  const std::string path = freshPath("train.sqlite");
  std::filesystem::copy_file(std::string(AILS_SOURCE_DIR) + "/docs/evolve-train10/train.sqlite", path);
  const Archive archive = Archive::open(path);
  int evaluated = 0;
  for (const auto& c : archive.candidates()) {
    EXPECT_NE(c.status, CandidateStatus::Generated);
    EXPECT_NE(c.status, CandidateStatus::Pending);
    evaluated += c.status == CandidateStatus::Evaluated;
  }
  EXPECT_GT(evaluated, 0);
  const ArchiveTotals totals = archive.totals();
  EXPECT_GT(totals.candidates, 0);
  EXPECT_EQ(totals.settled, totals.candidates);  // the run finished
}

}  // namespace
}  // namespace ails::test
