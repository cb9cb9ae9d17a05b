#include "XmlTree.h"

#include <cctype>
#include <sstream>

namespace ails::test {
namespace {

class Reader {
 public:
  explicit Reader(const std::string& text) : s_(text) {}

  XmlElement document() {
    skipMisc();
    XmlElement root = element();
    skipMisc();
    if (i_ != s_.size()) fail("text after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("offset " + std::to_string(i_) + ": " + what);
  }
  bool startsWith(const char* prefix) const {
    return s_.compare(i_, std::char_traits<char>::length(prefix), prefix) == 0;
  }
  void skipSpace() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  void skipMisc() {
    for (;;) {
      skipSpace();
      if (startsWith("<!--")) {
        const auto end = s_.find("-->", i_);
        if (end == std::string::npos) fail("unterminated comment");
        i_ = end + 3;
      } else if (startsWith("<?")) {
        const auto end = s_.find("?>", i_);
        if (end == std::string::npos) fail("unterminated declaration");
        i_ = end + 2;
      } else {
        return;
      }
    }
  }
  std::string name() {
    const std::size_t start = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '-' || s_[i_] == '_' ||
                              s_[i_] == ':' || s_[i_] == '.'))
      ++i_;
    if (i_ == start) fail("expected a name");
    return s_.substr(start, i_ - start);
  }
  std::string entity() {
    const auto end = s_.find(';', i_);
    if (end == std::string::npos || end - i_ > 10) fail("bad entity");
    const std::string e = s_.substr(i_ + 1, end - i_ - 1);
    i_ = end + 1;
    if (e == "lt") return "<";
    if (e == "gt") return ">";
    if (e == "amp") return "&";
    if (e == "apos") return "'";
    if (e == "quot") return "\"";
    if (e.size() > 1 && e[0] == '#') {
      const long code = e[1] == 'x' ? std::stol(e.substr(2), nullptr, 16) : std::stol(e.substr(1));
      if (code < 128) return std::string(1, static_cast<char>(code));
      return "?";
    }
    fail("unknown entity &" + e + ";");
  }
  XmlElement element() {
    if (!startsWith("<")) fail("expected '<'");
    ++i_;
    XmlElement e;
    e.name = name();
    for (;;) {
      skipSpace();
      if (startsWith("/>")) {
        i_ += 2;
        return e;
      }
      if (startsWith(">")) {
        ++i_;
        break;
      }
      const std::string key = name();
      skipSpace();
      if (!startsWith("=")) fail("expected '=' after " + key);
      ++i_;
      skipSpace();
      if (i_ >= s_.size() || (s_[i_] != '\'' && s_[i_] != '"')) fail("expected a quoted value for " + key);
      const char quote = s_[i_++];
      std::string value;
      while (i_ < s_.size() && s_[i_] != quote) {
        if (s_[i_] == '<') fail("'<' in the value of " + key);
        if (s_[i_] == '&')
          value += entity();
        else
          value += s_[i_++];
      }
      if (i_ >= s_.size()) fail("unterminated value of " + key);
      ++i_;
      if (!e.attributes.emplace(key, value).second) fail("attribute " + key + " twice");
    }
    for (;;) {
      if (i_ >= s_.size()) fail("<" + e.name + "> not closed");
      if (startsWith("</")) {
        i_ += 2;
        if (name() != e.name) fail("mismatched end tag of <" + e.name + ">");
        skipSpace();
        if (!startsWith(">")) fail("expected '>'");
        ++i_;
        return e;
      }
      if (startsWith("<!--")) {
        skipMisc();
      } else if (startsWith("<")) {
        e.children.push_back(element());
      } else if (s_[i_] == '&') {
        e.text += entity();
      } else {
        if (s_[i_] == '>') fail("'>' in text");
        e.text += s_[i_++];
      }
    }
  }

  const std::string& s_;
  std::size_t i_ = 0;
};

void collect(const XmlElement& e, const std::function<bool(const XmlElement&)>& match,
             std::vector<const XmlElement*>& out) {
  if (match(e)) out.push_back(&e);
  for (const auto& c : e.children) collect(c, match, out);
}

}  // namespace

std::string XmlElement::attribute(const std::string& key) const {
  auto it = attributes.find(key);
  return it == attributes.end() ? "" : it->second;
}

bool XmlElement::hasClass(const std::string& cls) const {
  std::istringstream words(attribute("class"));
  for (std::string w; words >> w;)
    if (w == cls) return true;
  return false;
}

XmlElement parseXml(const std::string& text) { return Reader(text).document(); }

std::vector<const XmlElement*> findAll(const XmlElement& root, const std::function<bool(const XmlElement&)>& match) {
  std::vector<const XmlElement*> out;
  collect(root, match, out);
  return out;
}

std::vector<const XmlElement*> byClass(const XmlElement& root, const std::string& cls) {
  return findAll(root, [&](const XmlElement& e) { return e.hasClass(cls); });
}

std::vector<std::string> textsUnder(const XmlElement& root, const std::string& cls) {
  std::vector<std::string> out;
  for (const XmlElement* group : byClass(root, cls))
    for (const XmlElement* t : findAll(*group, [](const XmlElement& e) { return e.name == "text"; }))
      out.push_back(t->text);
  return out;
}

}  // namespace ails::test
