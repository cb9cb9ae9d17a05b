// The archive's files: it creates only a new one and opens only a real one.

#include "evolve/Archive.h"
#include "solver/InputError.h"
#include "tests/evolve/EvolveTestSupport.h"

#include <gtest/gtest.h>

#include <fstream>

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

}  // namespace
}  // namespace ails::test
