#include "evolve/ContentHash.h"

#include <gtest/gtest.h>

#include <string>

namespace ails::test {
namespace {

using evolve::ContentHash;
using evolve::contentHash;

TEST(ContentHash, IsFnv1a64) {
  EXPECT_EQ(contentHash(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(contentHash("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(contentHash("foobar"), 0x85944171f73967e8ULL);
}

TEST(ContentHash, AddsPiecesAsOneStream) {
  ContentHash pieces;
  pieces.add("foo");
  pieces.add("bar");
  EXPECT_EQ(pieces.value(), contentHash("foobar"));
}

TEST(ContentHash, AddsANumberAsItsEightBytesLeastSignificantFirst) {
  ContentHash number;
  number.add(std::uint64_t{0x0102030405060708ULL});
  EXPECT_EQ(number.value(), contentHash(std::string("\x08\x07\x06\x05\x04\x03\x02\x01", 8)));
}

}  // namespace
}  // namespace ails::test
