#pragma once
// The language reference as markdown, generated from the checker's own tables
// (built-ins, loop sources, runtime statuses, limits), so that documentation
// and prompts cannot drift from what the checker accepts. Every ```rh block in
// it is a whole program that checks, and every precedence example means what
// it says (tests/dsl/ReferenceTest.cpp).

#include <string>
#include <vector>

namespace ails::dsl {

std::string languageReference();

// An expression and the same expression with every grouping written out.
struct PrecedenceExample {
  const char* written;
  const char* means;
};
const std::vector<PrecedenceExample>& precedenceExamples();

}  // namespace ails::dsl
