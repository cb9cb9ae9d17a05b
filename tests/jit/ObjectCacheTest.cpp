// The persistent compile cache: a dropped program's object is found on disk
// and loaded without compiling; damaged entries are compiled again; each key
// has its own entry; `off` and an unusable directory mean no cache. Every
// test works in a temporary directory of its own, never in $HOME.

#include "jit/Jit.h"
#include "jit/ObjectCache.h"
#include "tests/dsl/DslTestSupport.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>

namespace ails::test {
namespace {

namespace fs = std::filesystem;

const solver::StartingState& state() {
  static const solver::StartingState s(readInstance("X-n101-k25.vrp"), 1, true);
  return s;
}

// A program no other test compiles, so that neither cache already holds it.
std::shared_ptr<const dsl::CheckedProgram> freshProgram() {
  static std::atomic<int> counter{0};
  const auto now = std::chrono::steady_clock::now().time_since_epoch().count();
  const std::string tag = std::to_string(::getpid()) + std::to_string(counter++) + std::to_string(now % 100000);
  return compileText("ruin cached() {\n    let tag = " + tag +
                     "\n    let centre = random_customer()\n    select(centre)\n"
                     "    for c in neighbours(centre) {\n        if count() >= omega {\n            break\n        }\n"
                     "        select(c)\n    }\n}\n");
}

// The program's run under the JIT from a fresh compile request; its code is dropped after.
RunRecord runJit(const std::shared_ptr<const dsl::CheckedProgram>& program) {
  return runOn(program, loader::Backend::Jit, state(), 12, 5, 100'000);
}

class ObjectCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = fs::temp_directory_path() / ("ails-jit-cache-test-" + std::to_string(::getpid()) + "-" +
                                              ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(directory_);
    setenv("AILS_JIT_CACHE", directory_.c_str(), 1);
  }
  void TearDown() override {
    setenv("AILS_JIT_CACHE", "off", 1);
    fs::remove_all(directory_);
  }
  int entries() const {
    if (!fs::exists(directory_)) return 0;
    return static_cast<int>(std::distance(fs::directory_iterator(directory_), fs::directory_iterator()));
  }
  fs::path onlyEntry() const { return fs::directory_iterator(directory_)->path(); }

  fs::path directory_;
};

TEST_F(ObjectCacheTest, ADroppedProgramIsLoadedFromDiskWithoutCompiling) {
  const auto program = freshProgram();
  const RunRecord reference = runOn(program, loader::Backend::Interpreter, state(), 12, 5, 100'000);
  const auto before = jit::jitCacheStats();
  EXPECT_EQ(runJit(program), reference);
  const auto first = jit::jitCacheStats();
  EXPECT_EQ(first.compilations, before.compilations + 1);
  EXPECT_EQ(first.diskStores, before.diskStores + 1);
  EXPECT_EQ(first.live, before.live) << "the code was dropped with its heuristic";
  EXPECT_EQ(entries(), 1);
  // As after a restart: nothing in memory, the object on disk.
  EXPECT_EQ(runJit(program), reference);
  const auto second = jit::jitCacheStats();
  EXPECT_EQ(second.diskHits, first.diskHits + 1);
  EXPECT_EQ(second.compilations, first.compilations) << "a hit is not compiled";
  EXPECT_EQ(second.diskStores, first.diskStores);
}

TEST_F(ObjectCacheTest, ACorruptOrTruncatedEntryIsCompiledAgainAndReplaced) {
  const auto program = freshProgram();
  const RunRecord reference = runJit(program);
  ASSERT_EQ(entries(), 1);
  const fs::path entry = onlyEntry();
  const auto size = fs::file_size(entry);
  for (const bool truncate : {false, true}) {
    if (truncate) {
      fs::resize_file(entry, size / 2);
    } else {
      std::fstream file(entry, std::ios::in | std::ios::out | std::ios::binary);
      file.seekp(static_cast<std::streamoff>(size - 100));
      file.put('\x5a').put('\xa5');
    }
    const auto before = jit::jitCacheStats();
    EXPECT_EQ(runJit(program), reference);
    const auto after = jit::jitCacheStats();
    EXPECT_EQ(after.diskHits, before.diskHits) << (truncate ? "truncated" : "corrupt");
    EXPECT_EQ(after.compilations, before.compilations + 1);
    EXPECT_EQ(after.diskStores, before.diskStores + 1);
    EXPECT_EQ(fs::file_size(entry), size) << "the entry is whole again";
  }
  const auto before = jit::jitCacheStats();
  EXPECT_EQ(runJit(program), reference);
  EXPECT_EQ(jit::jitCacheStats().diskHits, before.diskHits + 1);
}

TEST_F(ObjectCacheTest, EachKeyHasItsOwnEntry) {
  const auto program = freshProgram();
  runJit(program);
  runJit(freshProgram());
  EXPECT_EQ(entries(), 2) << "another source";
  setenv("AILS_JIT_PASSES", "O1", 1);
  const auto before = jit::jitCacheStats();
  runJit(program);
  unsetenv("AILS_JIT_PASSES");
  EXPECT_EQ(jit::jitCacheStats().diskHits, before.diskHits);
  EXPECT_EQ(entries(), 3) << "another pass pipeline";
  // The key holds the code generator's hash, LLVM's version and the host CPU.
  EXPECT_EQ(std::string(jit::generatorHash()).size(), 64u);
  EXPECT_NE(jit::ObjectCache::entryPath(directory_, "a"), jit::ObjectCache::entryPath(directory_, "b"));
}

TEST_F(ObjectCacheTest, OffMeansNoCache) {
  setenv("AILS_JIT_CACHE", "off", 1);
  EXPECT_FALSE(jit::cacheDirectory());
  const auto program = freshProgram();
  const auto before = jit::jitCacheStats();
  runJit(program);
  runJit(program);
  const auto after = jit::jitCacheStats();
  EXPECT_EQ(after.compilations, before.compilations + 2);
  EXPECT_EQ(after.diskStores, before.diskStores);
  EXPECT_EQ(after.diskHits, before.diskHits);
  EXPECT_FALSE(fs::exists(directory_));
}

TEST_F(ObjectCacheTest, AnUnwritableDirectoryIsNoCacheWithOneWarningAtMost) {
  std::ofstream(directory_.string() + ".file") << "a file where the directory should be";
  setenv("AILS_JIT_CACHE", (directory_.string() + ".file/jit").c_str(), 1);
  const auto before = jit::jitCacheStats();
  ::testing::internal::CaptureStderr();
  const auto program = freshProgram();
  const RunRecord first = runJit(program);
  const RunRecord second = runJit(freshProgram());
  const std::string errors = ::testing::internal::GetCapturedStderr();
  fs::remove(directory_.string() + ".file");
  EXPECT_EQ(first, runOn(program, loader::Backend::Interpreter, state(), 12, 5, 100'000));
  EXPECT_EQ(jit::jitCacheStats().compilations, before.compilations + 2);
  EXPECT_EQ(jit::jitCacheStats().diskStores, before.diskStores);
  std::size_t warnings = 0;
  for (auto at = errors.find("warning"); at != std::string::npos; at = errors.find("warning", at + 1)) ++warnings;
  EXPECT_LE(warnings, 1u) << errors;
}

TEST_F(ObjectCacheTest, TheDefaultLocationFollowsXdgThenHome) {
  const std::string xdg = std::getenv("XDG_CACHE_HOME") ? std::getenv("XDG_CACHE_HOME") : "";
  const std::string home = std::getenv("HOME") ? std::getenv("HOME") : "";
  unsetenv("AILS_JIT_CACHE");
  setenv("XDG_CACHE_HOME", "/x/cache", 1);
  setenv("HOME", "/h", 1);
  EXPECT_EQ(jit::cacheDirectory(), fs::path("/x/cache/ails/jit"));
  setenv("XDG_CACHE_HOME", "relative", 1);  // not absolute: ignored, as the XDG spec says
  EXPECT_EQ(jit::cacheDirectory(), fs::path("/h/.cache/ails/jit"));
  unsetenv("XDG_CACHE_HOME");
  EXPECT_EQ(jit::cacheDirectory(), fs::path("/h/.cache/ails/jit"));
  setenv("AILS_JIT_CACHE", directory_.c_str(), 1);
  EXPECT_EQ(jit::cacheDirectory(), directory_);
  if (xdg.empty())
    unsetenv("XDG_CACHE_HOME");
  else
    setenv("XDG_CACHE_HOME", xdg.c_str(), 1);
  setenv("HOME", home.c_str(), 1);
}

TEST_F(ObjectCacheTest, EvictionRemovesTheLeastRecentlyUsedBeyondTheBound) {
  fs::create_directories(directory_);
  const auto now = fs::file_time_type::clock::now();
  for (int i = 0; i < 8; ++i) {
    const fs::path file = directory_ / ("entry" + std::to_string(i) + ".rhobj");
    std::ofstream(file) << std::string(1000, 'x');
    fs::last_write_time(file, now - std::chrono::hours(8 - i));  // entry0 is the oldest
  }
  jit::evictOldest(directory_, 8000);
  EXPECT_EQ(entries(), 8) << "within the bound";
  jit::evictOldest(directory_, 6000);
  EXPECT_EQ(entries(), 4) << "down to three quarters of the bound";
  for (int i = 0; i < 8; ++i) EXPECT_EQ(fs::exists(directory_ / ("entry" + std::to_string(i) + ".rhobj")), i >= 4) << i;
}

}  // namespace
}  // namespace ails::test
