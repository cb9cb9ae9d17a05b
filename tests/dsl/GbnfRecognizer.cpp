#include "tests/dsl/GbnfRecognizer.h"

#include <cctype>
#include <stdexcept>

namespace ails::test {

namespace {

using Element = GbnfGrammar::Element;
using Alternatives = GbnfGrammar::Alternatives;

class GrammarReader {
 public:
  explicit GrammarReader(const std::string& text) : s_(text) {}

  std::map<std::string, Alternatives> run() {
    std::map<std::string, Alternatives> rules;
    skip(true);
    while (p_ < s_.size()) {
      const std::string name = identifier();
      skip(false);
      if (s_.compare(p_, 3, "::=") != 0) fail("expected ::=");
      p_ += 3;
      rules[name] = alternatives(false);
      skip(true);
    }
    return rules;
  }

 private:
  [[noreturn]] void fail(const std::string& what) {
    throw std::runtime_error("GBNF: " + what + " at offset " + std::to_string(p_));
  }
  // Whitespace and comments; newlines end a rule unless inside a group.
  void skip(bool newlines) {
    while (p_ < s_.size()) {
      if (s_[p_] == '#') {
        while (p_ < s_.size() && s_[p_] != '\n') ++p_;
      } else if (s_[p_] == ' ' || s_[p_] == '\t' || (newlines && (s_[p_] == '\n' || s_[p_] == '\r'))) {
        ++p_;
      } else {
        return;
      }
    }
  }
  std::string identifier() {
    const std::size_t begin = p_;
    while (p_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[p_])) || s_[p_] == '-' || s_[p_] == '_')) ++p_;
    if (p_ == begin) fail("expected a rule name");
    return s_.substr(begin, p_ - begin);
  }
  char escaped() {
    char c = s_[p_++];
    if (c != '\\') return c;
    c = s_[p_++];
    switch (c) {
      case 'n': return '\n';
      case 't': return '\t';
      case 'r': return '\r';
      default: return c;
    }
  }
  // A rule's body ends at a newline that is not followed by a continuation
  // (an indented line starting with '|' or more elements).
  bool atRuleEnd(bool inGroup) {
    skip(inGroup);
    if (p_ >= s_.size()) return true;
    if (s_[p_] == '\n' || s_[p_] == '\r') {
      std::size_t q = p_;
      while (q < s_.size() && (s_[q] == '\n' || s_[q] == '\r' || s_[q] == ' ' || s_[q] == '\t')) ++q;
      // A continuation line is indented.
      if (q < s_.size() && q > p_ + 1 && (s_[p_ + 1] == ' ' || s_[p_ + 1] == '\t')) {
        p_ = q;
        return false;
      }
      return true;
    }
    return false;
  }
  Alternatives alternatives(bool inGroup) {
    Alternatives alts(1);
    while (true) {
      if (atRuleEnd(inGroup)) {
        if (inGroup) fail("unclosed group");
        return alts;
      }
      const char c = s_[p_];
      if (c == ')') {
        if (!inGroup) fail("unexpected )");
        ++p_;
        return alts;
      }
      if (c == '|') {
        ++p_;
        alts.emplace_back();
        continue;
      }
      Element e;
      if (c == '"') {
        ++p_;
        e.kind = Element::Kind::Literal;
        while (p_ < s_.size() && s_[p_] != '"') e.text += escaped();
        if (p_ >= s_.size()) fail("unclosed literal");
        ++p_;
      } else if (c == '[') {
        ++p_;
        e.kind = Element::Kind::Class;
        if (s_[p_] == '^') {
          e.negated = true;
          ++p_;
        }
        while (p_ < s_.size() && s_[p_] != ']') {
          const char lo = escaped();
          char hi = lo;
          if (s_[p_] == '-' && s_[p_ + 1] != ']') {
            ++p_;
            hi = escaped();
          }
          e.ranges.emplace_back(lo, hi);
        }
        ++p_;
      } else if (c == '(') {
        ++p_;
        e.kind = Element::Kind::Group;
        e.group = alternatives(true);
      } else {
        e.kind = Element::Kind::Rule;
        e.text = identifier();
      }
      if (p_ < s_.size() && (s_[p_] == '*' || s_[p_] == '+' || s_[p_] == '?')) e.repeat = s_[p_++];
      alts.back().push_back(std::move(e));
    }
  }

  const std::string& s_;
  std::size_t p_ = 0;
};

class Matcher {
 public:
  Matcher(const std::map<std::string, Alternatives>& rules, const std::string& input) : rules_(rules), in_(input) {}

  std::set<std::size_t> rule(const std::string& name, std::size_t pos) {
    const auto key = std::make_pair(name, pos);
    if (const auto it = memo_.find(key); it != memo_.end()) return it->second;
    memo_[key] = {};  // no left recursion: a re-entry at the same position matches nothing
    const auto result = alternatives(rules_.at(name), pos);
    memo_[key] = result;
    return result;
  }

 private:
  std::set<std::size_t> alternatives(const Alternatives& alts, std::size_t pos) {
    std::set<std::size_t> ends;
    for (const auto& seq : alts) {
      std::set<std::size_t> frontier{pos};
      for (const auto& e : seq) {
        std::set<std::size_t> next;
        for (const std::size_t p : frontier)
          for (const std::size_t q : repeated(e, p)) next.insert(q);
        frontier = std::move(next);
        if (frontier.empty()) break;
      }
      ends.insert(frontier.begin(), frontier.end());
    }
    return ends;
  }

  std::set<std::size_t> repeated(const Element& e, std::size_t pos) {
    if (e.repeat == 0) return once(e, pos);
    std::set<std::size_t> all;
    if (e.repeat != '+') all.insert(pos);
    std::set<std::size_t> frontier{pos};
    while (!frontier.empty()) {
      std::set<std::size_t> next;
      for (const std::size_t p : frontier)
        for (const std::size_t q : once(e, p))
          if (q != p && all.insert(q).second) next.insert(q);
      if (e.repeat == '?') break;
      frontier = std::move(next);
    }
    return all;
  }

  std::set<std::size_t> once(const Element& e, std::size_t pos) {
    switch (e.kind) {
      case Element::Kind::Literal:
        if (in_.compare(pos, e.text.size(), e.text) == 0) return {pos + e.text.size()};
        return {};
      case Element::Kind::Class: {
        if (pos >= in_.size()) return {};
        bool inside = false;
        for (const auto& [lo, hi] : e.ranges) inside |= in_[pos] >= lo && in_[pos] <= hi;
        if (inside != e.negated) return {pos + 1};
        return {};
      }
      case Element::Kind::Rule: return rule(e.text, pos);
      case Element::Kind::Group: return alternatives(e.group, pos);
    }
    return {};
  }

  const std::map<std::string, Alternatives>& rules_;
  const std::string& in_;
  std::map<std::pair<std::string, std::size_t>, std::set<std::size_t>> memo_;
};

void checkReferences(const std::map<std::string, Alternatives>& rules, const Alternatives& alts) {
  for (const auto& seq : alts)
    for (const auto& e : seq) {
      if (e.kind == Element::Kind::Rule && !rules.count(e.text))
        throw std::runtime_error("GBNF: undefined rule " + e.text);
      if (e.kind == Element::Kind::Group) checkReferences(rules, e.group);
    }
}

}  // namespace

GbnfGrammar::GbnfGrammar(const std::string& text) : rules_(GrammarReader(text).run()) {
  for (const auto& [name, alts] : rules_) checkReferences(rules_, alts);
}

bool GbnfGrammar::accepts(const std::string& input, const std::string& root) const {
  const auto ends = Matcher(rules_, input).rule(root, 0);
  return ends.count(input.size()) > 0;
}

}  // namespace ails::test
