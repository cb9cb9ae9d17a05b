// The archive's files: it creates only a new one and opens only a real one;
// opened to be read, it writes nothing, and reads what a run under way wrote.

#include "evolve/Archive.h"
#include "solver/InputError.h"
#include "tests/evolve/EvolveTestSupport.h"

#include <gtest/gtest.h>

#include <sqlite3.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace ails::test {
namespace {

using namespace evolve;

TEST(Archive, RefusesToOverwriteAndToOpenWhatIsNotThere) {
  const std::string path = freshPath("once.sqlite");
  Archive::create(path, "{}");
  EXPECT_THROW(Archive::create(path, "{}"), solver::InputError);
  EXPECT_THROW(Archive::open(freshPath("missing.sqlite")), solver::InputError);
  const std::string junk = freshPath("junk.sqlite");
  std::ofstream(junk) << "not a database at all, just text long enough to be read as a header of one......";
  EXPECT_THROW(Archive::open(junk), solver::InputError);
}

std::string bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

LlmCallRecord callRecord(int slot) {
  LlmCallRecord r;
  r.generation = 1, r.slot = slot, r.purpose = "generate", r.answer = "answer", r.finishReason = "length";
  return r;
}

TEST(Archive, ReadOnlyWritesNothingAndMakesNoSideFiles) {
  namespace fs = std::filesystem;
  const std::string path = freshPath("read-only.sqlite");
  Archive::create(path, "{\"a\": 1}").insertLlmCall(callRecord(0));
  ASSERT_FALSE(fs::exists(path + "-wal"));
  const std::string before = bytesOf(path);
  const auto mtime = fs::last_write_time(path);
  {
    Archive archive = Archive::openReadOnly(path);
    EXPECT_EQ(archive.config(), "{\"a\": 1}");
    ASSERT_EQ(archive.llmCalls().size(), 1u);
    EXPECT_EQ(archive.llmCalls()[0].finishReason, "length");
    EXPECT_TRUE(archive.validationRuns().empty());
    EXPECT_ANY_THROW(archive.insertLlmCall(callRecord(1)));
    EXPECT_ANY_THROW(archive.setMeta("k", "v"));
    EXPECT_FALSE(fs::exists(path + "-wal"));
    EXPECT_FALSE(fs::exists(path + "-shm"));
  }
  EXPECT_EQ(bytesOf(path), before);
  EXPECT_EQ(fs::last_write_time(path), mtime);
  EXPECT_FALSE(fs::exists(path + "-wal"));
  EXPECT_FALSE(fs::exists(path + "-shm"));
  EXPECT_THROW(Archive::openReadOnly(freshPath("missing-ro.sqlite")), solver::InputError);
}

TEST(Archive, ReadOnlyReadsTheRecordsOfARunUnderWay) {
  const std::string path = freshPath("under-way.sqlite");
  Archive writer = Archive::create(path, "{}");
  writer.insertLlmCall(callRecord(0));
  writer.insertLlmCall(callRecord(1));
  ASSERT_TRUE(std::filesystem::exists(path + "-wal"));  // the records are in the -wal file, not yet in the file
  EXPECT_EQ(Archive::openReadOnly(path).llmCalls().size(), 2u);
}

TEST(Archive, AnArchiveFromBeforeTheFinishReasonIsReadAndUpgraded) {
  const std::string path = freshPath("old.sqlite");
  Archive::create(path, "{}").insertLlmCall(callRecord(0));
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "ALTER TABLE llm_calls DROP COLUMN finish_reason; DROP TABLE validation_runs", nullptr,
                         nullptr, nullptr),
            SQLITE_OK)
      << sqlite3_errmsg(db);
  sqlite3_close(db);
  {
    const Archive old = Archive::openReadOnly(path);
    ASSERT_EQ(old.llmCalls().size(), 1u);
    EXPECT_EQ(old.llmCalls()[0].finishReason, "");
    EXPECT_TRUE(old.validationRuns().empty());
  }
  Archive upgraded = Archive::open(path);
  upgraded.insertLlmCall(callRecord(1));
  EXPECT_EQ(upgraded.llmCalls().back().finishReason, "length");
}

}  // namespace
}  // namespace ails::test
