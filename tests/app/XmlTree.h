#pragma once
// A strict reader for the XML the pictures are written in (elements,
// attributes, text, comments, the five named entities and numeric ones): it
// throws on anything not well-formed, so a test can tell a picture parses.

#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace ails::test {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;  // the element's own text, entities decoded
  std::vector<XmlElement> children;

  std::string attribute(const std::string& key) const;  // "" when absent
  bool hasClass(const std::string& cls) const;          // one of the words of its class attribute
};

// Throws std::runtime_error ("offset N: ...") when `text` is not one well-formed element.
XmlElement parseXml(const std::string& text);
// Every element under (and including) `root` that `match` accepts, in document order.
std::vector<const XmlElement*> findAll(const XmlElement& root, const std::function<bool(const XmlElement&)>& match);
std::vector<const XmlElement*> byClass(const XmlElement& root, const std::string& cls);
// The text of every <text> element under the elements of class `cls`.
std::vector<std::string> textsUnder(const XmlElement& root, const std::string& cls);

}  // namespace ails::test
