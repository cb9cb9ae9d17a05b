#include "evolve/ProgramCache.h"

#include "evolve/ContentHash.h"
#include "loader/ProgramLoader.h"
#include "solver/InputError.h"

#include <gtest/gtest.h>

#include <memory>
#include <thread>
#include <vector>

#ifdef AILS_HAVE_JIT
#include "jit/Jit.h"
#endif

namespace ails::test {
namespace {

using namespace evolve;

std::unique_ptr<ProgramCache> makeCache(loader::Backend backend, std::size_t compiledLimit) {
  return std::make_unique<ProgramCache>(backend, compiledLimit);
}

// A candidate as the evolution loop sends it: its source (not in canonical form) and the hash of its canonical form.
struct Sent {
  std::uint64_t hash;
  CandidateSource source;
};

Sent candidate(const std::string& name) {
  CandidateSource source{name + ".rh", "# " + name + "\nruin " + name + "() { select(random_customer()) }\n"};
  return {contentHash(loader::checkSource(source.text, source.fileName)->canonical), source};
}

std::string messageOf(ProgramCache& cache, std::uint64_t hash, const CandidateSource* source) {
  try {
    cache.program(hash, source);
  } catch (const solver::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ProgramCache, GivesTheCheckedProgramOfTheHashAndKeepsIt) {
  const auto cache = makeCache(loader::Backend::Interpreter, 4);
  const Sent a = candidate("cache_a");
  const auto program = cache->program(a.hash, &a.source);
  ASSERT_TRUE(program);
  EXPECT_EQ(contentHash(program->canonical), a.hash);
  EXPECT_EQ(program->file.name(), "cache_a.rh");
  EXPECT_EQ(cache->program(a.hash, nullptr), program);
  EXPECT_EQ(cache->program(a.hash, &a.source), program);
}

TEST(ProgramCache, KeepsTheMostRecentlyUsedCompiledAndEverySourceKnown) {
  const auto cache = makeCache(loader::Backend::Interpreter, 2);
  const Sent a = candidate("cache_a"), b = candidate("cache_b"), c = candidate("cache_c");
  const auto programA = cache->program(a.hash, &a.source);
  const auto programB = cache->program(b.hash, &b.source);
  EXPECT_EQ(cache->program(a.hash, nullptr), programA);     // a is now more recent than b
  const auto programC = cache->program(c.hash, &c.source);  // over the limit: b goes
  EXPECT_EQ(cache->program(a.hash, nullptr), programA);
  const auto programBAgain = cache->program(b.hash, nullptr);  // compiled again from the source sent before: c goes
  EXPECT_NE(programBAgain, programB);
  EXPECT_EQ(programBAgain->canonical, programB->canonical);
  EXPECT_EQ(cache->program(a.hash, nullptr), programA);
  EXPECT_NE(cache->program(c.hash, nullptr), programC);
}

TEST(ProgramCache, ALimitOfZeroKeepsOneCompiled) {
  const auto cache = makeCache(loader::Backend::Interpreter, 0);
  const Sent a = candidate("cache_a");
  const auto program = cache->program(a.hash, &a.source);
  EXPECT_EQ(cache->program(a.hash, nullptr), program);
}

TEST(ProgramCache, RefusesAHashItHasNoSourceFor) {
  const auto cache = makeCache(loader::Backend::Interpreter, 4);
  EXPECT_NE(messageOf(*cache, 12345, nullptr).find("no source was sent for candidate hash 12345"), std::string::npos);
}

TEST(ProgramCache, RefusesASourceThatDoesNotCheck) {
  const auto cache = makeCache(loader::Backend::Interpreter, 4);
  const CandidateSource broken{"broken.rh", "ruin broken() {\n    let x = 1 + true\n}\n"};
  EXPECT_NE(messageOf(*cache, contentHash(broken.text), &broken).find("error(s) in broken.rh"), std::string::npos);
}

TEST(ProgramCache, RefusesASourceWhoseCanonicalFormHasAnotherHash) {
  const auto cache = makeCache(loader::Backend::Interpreter, 4);
  const Sent a = candidate("cache_a"), b = candidate("cache_b");
  const std::string expected = "does not have the hash it was sent with";
  EXPECT_NE(messageOf(*cache, contentHash(a.source.text), &a.source).find(expected), std::string::npos)
      << "the hash of the text as written, not of its canonical form";
  EXPECT_NE(messageOf(*cache, b.hash, &a.source).find(expected), std::string::npos);
}

TEST(ProgramCache, ThreadsAskingForTheSameProgramShareOne) {
  const auto cache = makeCache(loader::Backend::Interpreter, 4);
  const Sent a = candidate("cache_a");
  std::vector<std::shared_ptr<const dsl::CheckedProgram>> programs(8);
  std::vector<std::thread> threads;
  for (auto& program : programs) threads.emplace_back([&] { program = cache->program(a.hash, &a.source); });
  for (auto& t : threads) t.join();
  for (const auto& program : programs) EXPECT_EQ(program, programs.front());
}

#ifdef AILS_HAVE_JIT
TEST(ProgramCache, HoldsTheJitCodeOfTheProgramsItKeepsCompiledOnly) {
  const jit::JitCacheStats before = jit::jitCacheStats();
  {
    const auto cache = makeCache(loader::Backend::Jit, 2);
    for (const char* name : {"cache_jit_a", "cache_jit_b", "cache_jit_c"}) {
      const Sent s = candidate(name);
      cache->program(s.hash, &s.source);
    }
    EXPECT_EQ(jit::jitCacheStats().compilations, before.compilations + 3);
    EXPECT_EQ(jit::jitCacheStats().live, before.live + 2);
    const Sent c = candidate("cache_jit_c");
    cache->program(c.hash, nullptr);
    EXPECT_EQ(jit::jitCacheStats().compilations, before.compilations + 3) << "a kept program is not compiled again";
  }
  EXPECT_EQ(jit::jitCacheStats().live, before.live);
}
#endif

}  // namespace
}  // namespace ails::test
