#pragma once
// A recognizer for GBNF grammars (llama.cpp's format), enough to test that
// grammar/rh.gbnf accepts what the parser accepts: rules, alternatives,
// groups, literals with escapes, character classes (ranges, negation), and
// the ? * + repetitions. Matching computes the set of end positions of each
// rule at each position (memoised), so it decides any grammar without left
// recursion.

#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace ails::test {

class GbnfGrammar {
 public:
  // Throws std::runtime_error on a malformed grammar or an undefined rule.
  explicit GbnfGrammar(const std::string& text);
  bool accepts(const std::string& input, const std::string& root = "root") const;

  struct Element {
    enum class Kind { Literal, Class, Rule, Group } kind;
    std::string text;                           // Literal; Rule: the name
    std::vector<std::pair<char, char>> ranges;  // Class
    bool negated = false;                       // Class
    std::vector<std::vector<Element>> group;    // Group
    char repeat = 0;                            // 0, '?', '*', '+'
  };
  using Alternatives = std::vector<std::vector<Element>>;

 private:
  std::map<std::string, Alternatives> rules_;
};

}  // namespace ails::test
