#pragma once
// The language reference as markdown, generated from the checker's own tables
// (built-ins, loop sources, runtime statuses), so that documentation and
// prompts cannot drift from what the checker accepts.

#include <string>

namespace ails::dsl {

std::string languageReference();

}  // namespace ails::dsl
