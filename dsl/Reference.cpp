#include "dsl/Reference.h"

#include "dsl/Builtins.h"
#include "dsl/Diagnostics.h"
#include "dsl/DslRuin.h"
#include "dsl/Parser.h"
#include "dsl/Runtime.h"
#include "dsl/Verifier.h"

namespace ails::dsl {
namespace {

// The variables the precedence examples use: a, b, c are bools, x, y, z ints.
const char* const kPrecedenceVariables = "a, b, c are bools and x, y, z ints";

std::string precedenceSection() {
  std::string out =
      "## Operators, from the tightest to the loosest\n\n"
      "| level | operators | groups |\n|---|---|---|\n"
      "| 1 | calls `f(...)`, indexing `a[i]`, parentheses | |\n"
      "| 2 | unary `-` | right to left |\n"
      "| 3 | `*` `/` `%` | left to right |\n"
      "| 4 | `+` `-` | left to right |\n"
      "| 5 | `==` `!=` `<` `<=` `>` `>=` | not at all: `x < y < z` is an error, write `x < y and y < z` |\n"
      "| 6 | `not` | right to left |\n"
      "| 7 | `and` | left to right, short-circuit |\n"
      "| 8 | `or` | left to right, short-circuit |\n\n"
      "So (where ";
  out += kPrecedenceVariables;
  out += "):\n";
  for (const auto& e : precedenceExamples()) out += "- `" + std::string(e.written) + "` means `" + e.means + "`\n";
  return out;
}

std::string helpersSection() {
  return "\n## Helper functions\n\n"
         "`fn name(p: type, ...) -> type { ... }` defines a helper with a result, `fn name(p: type, ...) { ... }`\n"
         "one without; every helper comes before the `ruin` block. Parameter types: int, float, bool, customer,\n"
         "route, `array(int|float|bool)` and `route_array(int|float|bool)`; a result is never an array.\n"
         "- A scalar parameter is a copy the helper may assign (`c = next(c)` leaves the caller's variable as it\n"
         "  was). An array parameter is the caller's array itself: pass an array variable of the same kind and\n"
         "  element type, and what the helper writes, the caller sees.\n"
         "- Arguments are evaluated left to right, all before the body runs; an int is accepted for a float.\n"
         "- A helper sees `omega`, its parameters and its own `let`s, not the heuristic's parameters: pass\n"
         "  those as arguments. It may call every built-in, including `select`, `offer` and the random ones.\n"
         "- `return value` (the value on the same line) ends a helper with a result, and every path through it\n"
         "  must end in one: an `if` counts only with an `else` whose branches all return; a loop never counts,\n"
         "  not even `while true`, so end such a helper with a `return` after the loop. In a helper without a\n"
         "  result `return` takes no value and ends the helper, not the heuristic.\n"
         "- The ruin block may call every helper; a helper only those defined above it, so there is no recursion.\n"
         "- Arrays are declared only in the ruin block (take one as a parameter instead). A helper cannot be named\n"
         "  like a built-in or a loop source. `break` and `continue` act on the helper's own loops.\n"
         "- At most " +
         std::to_string(kMaxHelpers) + " helpers of at most " + std::to_string(kMaxHelperParams) +
         " parameters, calls nested at most " + std::to_string(kMaxHelperDepth) +
         " deep. A call costs fuel as if\n"
         "  the helper's body stood where it is called; a fault in a helper is reported at the helper's line.\n\n"
         "```rh\n"
         "fn walk_along(c: customer, taken: array(bool), steps: int) -> int {\n"
         "    let added = 0\n"
         "    for i in range(0, steps) {\n"
         "        if is_depot(c) or count() >= omega { break }\n"
         "        if not taken[c] and select(c) {\n"
         "            taken[c] = true\n"
         "            added += 1\n"
         "        }\n"
         "        c = next(c)\n"
         "    }\n"
         "    return added\n"
         "}\n\n"
         "ruin strings(length: int = 5) {\n"
         "    let taken = array(false)\n"
         "    while count() < omega {\n"
         "        walk_along(random_unselected(), taken, length)\n"
         "    }\n"
         "}\n"
         "```\n";
}

std::string faultsSection() {
  std::string out;
  for (int s = 1; s <= static_cast<int>(RuntimeStatus::PoolFull); ++s) {
    const auto status = static_cast<RuntimeStatus>(s);
    out += "- " + std::string(statusCode(status)) + ": " + statusMessage(status) + "\n";
  }
  return out;
}

}  // namespace

const std::vector<PrecedenceExample>& precedenceExamples() {
  static const std::vector<PrecedenceExample> examples = {
      {"not a == b and c", "(not (a == b)) and c"},
      {"a or b and c", "a or (b and c)"},
      {"not a or b", "(not a) or b"},
      {"x + y * z == z", "(x + (y * z)) == z"},
      {"-x * y", "(-x) * y"},
      {"x - y - z", "(x - y) - z"},
      {"x / y * z", "(x / y) * z"},
  };
  return examples;
}

std::string languageReference() {
  std::string out =
      "# The .rh ruin-heuristic language\n\n"
      "A heuristic is one function: `ruin NAME(PARAM: int|float = DEFAULT, ...) { STATEMENTS }`, after any\n"
      "helper functions (`fn`, below). It selects `omega` customers (a read-only int) to remove from the\n"
      "current solution; the selection is the result.\n"
      "An int default is a whole number from -9223372036854775808 to 9223372036854775807, a float default\n"
      "any number; a setting (`--param step=3`, `--ruin h.rh:step=3`) is written as a default is, and both\n"
      "are exact.\n\n"
      "## Statements\n\n"
      "- `let x = value` declares a variable; its type is the value's. A name can be declared once per block;\n"
      "  an inner block may declare the same name again, which hides the outer one until the block ends.\n"
      "- `x = value` and `x += value` (also `-=`, `*=`, `/=`) assign. `omega`, the parameters and loop variables\n"
      "  are read-only (error E305): copy one into a `let` to change it.\n"
      "- `a[i] = value` and `a[i] += value` (also `-=`, `*=`, `/=` on number arrays) assign an element.\n"
      "- `if cond { } else if cond { } else { }`, `while cond { }`, `for x in SOURCE(...) { }`, `break`,\n"
      "  `continue`, `return` (in the ruin block it ends the heuristic and takes no value), and calls: a call\n"
      "  may stand alone as a statement, its value (if any) dropped, as `select(c)` or a helper's. A variable\n"
      "  that is never read is allowed.\n"
      "- Statements are separated by line ends or `;`, and a block may stand on one line:\n"
      "  `if selected(c) { continue }` and `let i = 0; let j = 1` are fine. After `return` the line must end\n"
      "  or `;` or `}` follow.\n"
      "- Comments start with `#` or `//` and run to the end of the line (LF, CR LF or CR).\n\n"
      "## Types and values\n\n"
      "int (64-bit; overflow wraps), float (IEEE double), bool, customer (a node id: customers are 1..n, the\n"
      "depot is node 0), route; and arrays: `array(init)` has an element per node (indexed by a customer or an\n"
      "int 0..n), `route_array(init)` one per route (indexed by a route or an int 0..num_routes()-1). An int is "
      "accepted where a float is wanted; nothing else converts implicitly:\n"
      "`int(c)` is a customer's id, `customer(i)` and `route(i)` check their argument, `float(i)` converts.\n"
      "`+ - * / %` work on numbers (an int and a float give a float; `%` needs two ints; `/` on ints\n"
      "truncates toward zero; an int `x / 0` and `x % 0` are 0; a float divided by 0 is inf or NaN).\n"
      "`==` and `!=` compare two numbers (an int with a float as floats), two bools, two customers (the same\n"
      "node) or two routes (the same route); `< <= > >=` compare numbers only; arrays are not compared.\n"
      "`and`, `or`, `not` take bools; `and` and `or` do not evaluate their right side when the left decides.\n\n" +
      precedenceSection() +
      "\n## The solution during a call\n\n"
      "The heuristic sees the current solution read-only: selecting a customer does not remove it, so\n"
      "`route_of`, `next`, `prev`, `route_size` and the loops keep describing the solution as it was when the\n"
      "call began. The routes are `route(0)` .. `route(num_routes() - 1)`, each with at least one customer;\n"
      "their numbering is fixed for the whole call (it may differ from one call to the next). Customer ids\n"
      "(1..n) and distances never change. `dist` is the instance's own distance, the one the solver\n"
      "minimises: for the X instances the Euclidean distance of `x` and `y` rounded to the nearest integer,\n"
      "so it can differ from `sqrt` of the coordinates by up to 0.5.\n\n"
      "## The selection\n\n"
      "- `select(c)` adds c once: selecting a selected customer (or the depot) does nothing and returns false.\n"
      "  `count()` is the number selected so far; `selected(depot())` is false.\n"
      "- Select exactly omega. Customers selected beyond the first omega are ignored. When a heuristic returns\n"
      "  (or faults) with fewer than omega, the solver adds customers at random and counts the call as underfilled;\n"
      "  `ails evolve` discards a candidate that underfills or faults on its probe states.\n"
      "- `offer(c, p)` puts c in a pool with priority p; the pool keeps every offer, a customer offered twice\n"
      "  included. `select_best(k)` goes through the pool from the highest priority down (equal priorities in\n"
      "  the order offered, NaN last) and selects each customer not selected yet until k were selected: a\n"
      "  customer offered twice is selected once, at its best priority, and counts once. It then empties the\n"
      "  pool and returns how many it selected (fewer than k when the pool ran out; 0 for k <= 0).\n" +
      helpersSection() + "\n## Loops\n\n";
  for (const auto& l : loopSources()) out += "- `" + std::string(l.signature) + "`: " + std::string(l.doc) + "\n";
  out +=
      "\nA loop's source is evaluated once, when the loop starts; `break` and `continue` act on the innermost\n"
      "loop.\n\n## Built-in functions\n\n";
  for (const auto& b : builtins()) out += "- `" + std::string(b.signature) + "`: " + std::string(b.doc) + "\n";
  out +=
      "\n## Limits and runtime faults\n\n"
      "Fuel measures work (the solver's `--fuel`, " +
      std::to_string(kDefaultFuel) +
      " per call by default): every loop iteration costs the size of its body, one unit per\n"
      "statement and operation, more for costly built-ins (`exp`, `log`, `pow`, `atan2`, `dist`, `offer`),\n"
      "whichever branches it takes. Code outside loops is free, except the built-ins whose work grows with\n"
      "the instance (`fill`, the route centroids, the scan of `random_unselected`): they charge it where called.\n"
      "At most " +
      std::to_string(kMaxArrays) +
      " arrays (node and route arrays together), declared at the top level. A fault ends the call; "
      "what was selected stands and the solver completes the selection at random, counting the event.\n\n" +
      faultsSection();
  out += "\nBlocks nest at most " + std::to_string(kMaxBlockDepth) +
         " deep (the branches of an `else if` chain are side by side, not nested), with at most\n" +
         std::to_string(kMaxStatementDepth) + " `else if` branches and blocks around a statement; at most " +
         std::to_string(kMaxBracketDepth) + " parentheses, brackets and\nargument lists inside one another, and " +
         std::to_string(kMaxExpressionHeight) + " operations inside one another in an expression. The first " +
         std::to_string(kMaxKeptDiagnostics) + " errors\nare shown, then how many more there were.\n";
  out +=
      "\n## Examples\n\n"
      "A random customer and its nearest neighbours:\n\n```rh\n"
      "ruin concentric() {\n"
      "    let centre = random_customer()\n"
      "    select(centre)\n"
      "    for c in neighbours(centre) {\n"
      "        if count() >= omega { break }\n"
      "        select(c)\n"
      "    }\n"
      "}\n```\n\n"
      "The omega customers nearest to a random one, by priority, with an array and compound assignment:\n\n"
      "```rh\n"
      "ruin nearest_by_pool(spread: float = 0.5) {\n"
      "    let seen = array(0)\n"
      "    let centre = random_customer()\n"
      "    offer(centre, 1.0)\n"
      "    for c in neighbours(centre) {\n"
      "        seen[c] += 1\n"
      "        offer(c, -dist(centre, c) * (1.0 + spread * random_float()))\n"
      "    }\n"
      "    select_best(omega)\n"
      "    while count() < omega { select(random_unselected()) }\n"
      "}\n```\n";
  return out;
}

}  // namespace ails::dsl
