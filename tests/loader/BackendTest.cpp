#include "loader/Backend.h"

#include "solver/InputError.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

TEST(BackendTest, NamesRoundTrip) {
  EXPECT_EQ(loader::parseBackend(loader::backendName(loader::Backend::Interpreter)), loader::Backend::Interpreter);
  if (loader::jitAvailable())
    EXPECT_EQ(loader::parseBackend(loader::backendName(loader::Backend::Jit)), loader::Backend::Jit);
}

TEST(BackendTest, NamedWhetherOrNotBuiltIn) {
  EXPECT_EQ(loader::backendNamed("jit"), loader::Backend::Jit);
  EXPECT_EQ(loader::backendNamed("interp"), loader::Backend::Interpreter);
  EXPECT_EQ(loader::backendNamed("auto"), std::nullopt);
  EXPECT_EQ(loader::backendNamed("JIT"), std::nullopt);
}

TEST(BackendTest, AutoIsTheJitWhenBuiltIn) {
  const loader::Backend expected = loader::jitAvailable() ? loader::Backend::Jit : loader::Backend::Interpreter;
  EXPECT_EQ(loader::parseBackend("auto"), expected);
  EXPECT_EQ(loader::defaultBackend(), expected);
}

TEST(BackendTest, RefusesUnknownNamesAndAMissingJit) {
  EXPECT_THROW(loader::parseBackend("llvm"), solver::InputError);
  EXPECT_THROW(loader::parseBackend(""), solver::InputError);
  if (!loader::jitAvailable()) EXPECT_THROW(loader::parseBackend("jit"), solver::InputError);
}

}  // namespace
}  // namespace ails::test
