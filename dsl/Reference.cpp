#include "dsl/Reference.h"

#include "dsl/Builtins.h"
#include "dsl/Diagnostics.h"
#include "dsl/DslRuin.h"
#include "dsl/Parser.h"
#include "dsl/Runtime.h"
#include "dsl/Verifier.h"

namespace ails::dsl {

std::string languageReference() {
  std::string out =
      "# The .rh ruin-heuristic language\n\n"
      "A heuristic is one function: `ruin NAME(PARAM: int|float = DEFAULT, ...) { STATEMENTS }`. It selects\n"
      "`omega` customers (a read-only int) to remove from the current solution; the selection is the result.\n"
      "An int default is a whole number from -9223372036854775808 to 9223372036854775807, a float default\n"
      "any number; a setting (`--param step=3`, `--ruin h.rh:step=3`) is written as a default is, and both\n"
      "are exact.\n\n"
      "Statements: `let x = value` (the type comes from the value), `x = value`, `x += value` (also -= *= /=),\n"
      "`a[i] = value`, `if cond { } else if cond { } else { }`, `while cond { }`, `for x in SOURCE(...) { }`,\n"
      "`break`, `continue`, `return`, and calls such as `select(c)`. One statement per line; `;` is optional.\n"
      "`return` ends the heuristic and takes no value: what follows it on its line is `;` or `}`.\n"
      "Comments start with `#` or `//` and run to the end of the line (LF, CR LF or CR).\n\n"
      "Types: int (64-bit, wrapping), float, bool, customer (a node id; the depot is node 0), route.\n"
      "An int is accepted where a float is wanted; nothing else converts implicitly: `int(c)` is a\n"
      "customer's id, `customer(i)` and `route(i)` check their argument. Operators: `+ - * / %` (`/` on ints\n"
      "truncates, `x / 0` and `x % 0` are 0), `== != < <= > >=`, `and or not` (short-circuit).\n\n"
      "## Loops\n\n";
  for (const auto& l : loopSources()) out += "- `" + std::string(l.signature) + "`: " + std::string(l.doc) + "\n";
  out += "\n## Built-in functions\n\n";
  for (const auto& b : builtins()) out += "- `" + std::string(b.signature) + "`: " + std::string(b.doc) + "\n";
  out +=
      "\n## Limits and runtime faults\n\n"
      "Fuel measures work (the solver's `--fuel`, " +
      std::to_string(kDefaultFuel) +
      " per call by default): every loop iteration costs the size of its body, one unit per\n"
      "statement and operation, more for costly built-ins (`exp`, `log`, `pow`, `atan2`, `dist`, `offer`),\n"
      "whichever branches it takes. Code outside loops is free.\n"
      "At most " +
      std::to_string(kMaxArrays) +
      " arrays, declared at the top level. A fault ends the call; "
      "what was selected stands and the solver completes the selection at random, counting the event.\n\n";
  for (int s = 1; s <= static_cast<int>(RuntimeStatus::PoolFull); ++s) {
    const auto status = static_cast<RuntimeStatus>(s);
    out += "- " + std::string(statusCode(status)) + ": " + statusMessage(status) + "\n";
  }
  out += "\nBlocks nest at most " + std::to_string(kMaxBlockDepth) +
         " deep (the branches of an `else if` chain are side by side, not nested), with at most\n" +
         std::to_string(kMaxStatementDepth) + " `else if` branches and blocks around a statement; at most " +
         std::to_string(kMaxBracketDepth) + " parentheses, brackets and\nargument lists inside one another, and " +
         std::to_string(kMaxExpressionHeight) + " operations inside one another in an expression. The first " +
         std::to_string(kMaxKeptDiagnostics) + " errors\nare shown, then how many more there were.\n";
  out +=
      "\n## Example\n\n```\n"
      "ruin concentric() {\n"
      "    let centre = random_customer()\n"
      "    select(centre)\n"
      "    for c in neighbours(centre) {\n"
      "        if count() >= omega {\n"
      "            break\n"
      "        }\n"
      "        select(c)\n"
      "    }\n"
      "}\n```\n";
  return out;
}

}  // namespace ails::dsl
