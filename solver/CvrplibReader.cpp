#include "solver/CvrplibReader.h"

#include "solver/InputError.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>

namespace ails::solver {
namespace {

constexpr long long kMaxDimension = 100'001;
constexpr int kMaxExplicitDimension = 10'000;  // two n x n double matrices while reading

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && isBlank(s.front())) s.remove_prefix(1);
  while (!s.empty() && isBlank(s.back())) s.remove_suffix(1);
  return s;
}

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  return out;
}

// Printable form of a token for messages (non-ASCII bytes escaped).
std::string shown(std::string_view token) {
  std::string out;
  for (unsigned char c : token.substr(0, 40)) {
    if (c >= 32 && c < 127) {
      out += static_cast<char>(c);
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", c);
      out += buf;
    }
  }
  return "'" + out + (token.size() > 40 ? "...'" : "'");
}

struct Token {
  std::string_view text;
  int line = 0;
};

// Walks the file's lines, tracking line numbers for messages.
class LineCursor {
 public:
  LineCursor(const std::string& text, std::string fileName) : file_(std::move(fileName)) {
    std::size_t start = 0;
    while (start <= text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string::npos) end = text.size();
      if (end == text.size() && start == end && !lines_.empty()) break;  // after the final newline
      lines_.emplace_back(text.data() + start, end - start);
      start = end + 1;
    }
  }

  const std::string& file() const { return file_; }
  bool atEnd() const { return index_ >= lines_.size(); }
  int lineNumber() const { return static_cast<int>(index_) + 1; }
  std::string_view line() const { return lines_[index_]; }
  void advance() { ++index_, column_ = 0; }

  // The next blank-separated token, crossing lines; empty text at end of file.
  Token nextToken() {
    while (!atEnd()) {
      std::string_view l = lines_[index_];
      while (column_ < l.size() && isBlank(l[column_])) ++column_;
      if (column_ < l.size()) {
        std::size_t end = column_;
        while (end < l.size() && !isBlank(l[end])) ++end;
        Token t{l.substr(column_, end - column_), lineNumber()};
        column_ = end;
        return t;
      }
      advance();
    }
    return {{}, static_cast<int>(lines_.size())};  // end of file: report the last line
  }

  Token peekToken() {
    std::size_t saveIndex = index_, saveColumn = column_;
    Token t = nextToken();
    index_ = saveIndex, column_ = saveColumn;
    return t;
  }

  // Leaves the cursor at the start of the line after the current token.
  void finishLine() {
    if (column_ > 0) advance();
  }

  InputError error(int line, const std::string& message) const { return inputErrorAt(file_, line, message); }

 private:
  std::string file_;
  std::vector<std::string_view> lines_;
  std::size_t index_ = 0, column_ = 0;
};

// "DEMAND_SECTION", "EOF": what ends a section early, as opposed to a malformed number.
bool looksLikeKeyword(std::string_view token) {
  if (token.size() < 3) return false;
  for (char c : token)
    if (!((c >= 'A' && c <= 'Z') || c == '_' || c == ':')) return false;
  return true;
}

// "DEMAND_SECTION", "DEMAND_SECTION :" or "DEMAND_SECTION:" alone on its line.
bool isSectionHeader(std::string_view line) {
  const std::string_view rest = trim(line.substr(std::min(line.size(), line.find_first_of(" \t:"))));
  return rest.empty() || rest == ":";
}

long long parseInteger(const LineCursor& cur, const Token& t, const std::string& what) {
  if (t.text.empty()) throw cur.error(t.line, "unexpected end of file: expected " + what);
  long long v = 0;
  auto [ptr, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), v);
  if (ec != std::errc() || ptr != t.text.data() + t.text.size()) {
    // Accept integral values written as reals ("12.0"), as some generators do.
    double d = 0;
    auto [p2, ec2] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), d);
    if (ec2 == std::errc() && p2 == t.text.data() + t.text.size() && std::isfinite(d) && d == std::floor(d) &&
        std::fabs(d) < 9e15)
      return static_cast<long long>(d);
    throw cur.error(t.line, "expected " + what + " (an integer), found " + shown(t.text));
  }
  return v;
}

double parseReal(const LineCursor& cur, const Token& t, const std::string& what) {
  if (t.text.empty()) throw cur.error(t.line, "unexpected end of file: expected " + what);
  double v = 0;
  auto [ptr, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), v);
  if (ec != std::errc() || ptr != t.text.data() + t.text.size() || !std::isfinite(v))
    throw cur.error(t.line, "expected " + what + " (a finite number), found " + shown(t.text));
  return v;
}

// Visits the (row, column) cells of an explicit matrix in the order the format lists them.
template <class Visit>
void forEachMatrixCell(const std::string& format, int n, Visit visit) {
  for (int i = 0; i < n; ++i) {
    int from = 0, to = n;  // FULL_MATRIX
    if (format == "LOWER_ROW") to = i;
    if (format == "LOWER_DIAG_ROW") to = i + 1;
    if (format == "UPPER_ROW") from = i + 1;
    if (format == "UPPER_DIAG_ROW") from = i;
    for (int j = from; j < to; ++j) visit(i, j);
  }
}

long long matrixEntries(const std::string& format, long long n) {
  if (format == "FULL_MATRIX") return n * n;
  if (format == "LOWER_ROW" || format == "UPPER_ROW") return n * (n - 1) / 2;
  return n * (n + 1) / 2;
}

const std::map<std::string, std::string>& unmodelledKeywords() {
  static const std::map<std::string, std::string> m = {
      {"DISTANCE", "a route-length limit (DISTANCE)"},
      {"SERVICE_TIME", "service times (SERVICE_TIME)"},
      {"VEHICLES", "a fleet-size limit (VEHICLES)"},
      {"TIME_WINDOW_SECTION", "time windows (TIME_WINDOW_SECTION)"},
      {"DURATION_SECTION", "travel durations (DURATION_SECTION)"},
      {"RELEASE_TIME_SECTION", "release times (RELEASE_TIME_SECTION)"},
      {"PRIZE_SECTION", "prizes for optional customers (PRIZE_SECTION)"},
      {"SERVICE_TIME_SECTION", "service times (SERVICE_TIME_SECTION)"},
      {"PICKUP_SECTION", "pickups (PICKUP_SECTION)"},
      {"BACKHAUL_SECTION", "backhauls (BACKHAUL_SECTION)"},
  };
  return m;
}

class Parser {
 public:
  Parser(const std::string& text, const std::string& file, const ReadOptions& options)
      : cur_(text, file), options_(options) {}

  Instance parse() {
    bool sawAnyLine = false;
    while (!cur_.atEnd()) {
      std::string_view line = trim(cur_.line());
      const int lineNo = cur_.lineNumber();
      if (line.empty()) {
        cur_.advance();
        continue;
      }
      std::size_t colon = line.find(':');
      std::string head = upper(trim(colon == std::string_view::npos ? line : line.substr(0, colon)));
      // A section keyword may be followed by blanks on its line.
      std::string firstWord = upper(line.substr(0, std::min(line.size(), line.find_first_of(" \t:"))));
      if (firstWord == "EOF") break;
      if (firstWord.size() > 8 && firstWord.ends_with("_SECTION") && isSectionHeader(line)) {
        cur_.advance();
        parseSection(firstWord, lineNo);
        sawAnyLine = true;
        continue;
      }
      if (colon == std::string_view::npos) {
        // Some published files (AGS Leuven1) start with the bare name, no "NAME :".
        if (!sawAnyLine && name_.empty() && line.find_first_of(" \t") == std::string_view::npos) {
          name_ = std::string(line);
          sawAnyLine = true;
          cur_.advance();
          continue;
        }
        throw cur_.error(lineNo, "expected 'KEYWORD : value' or a section, found " + shown(line));
      }
      parseKeyword(head, trim(line.substr(colon + 1)), lineNo);
      sawAnyLine = true;
      cur_.advance();
    }
    return build();
  }

 private:
  void parseKeyword(const std::string& key, std::string_view value, int lineNo) {
    auto unmodelled = unmodelledKeywords().find(key);
    if (unmodelled != unmodelledKeywords().end())
      throw cur_.error(lineNo,
                       "this file has " + unmodelled->second + ", a constraint this CVRP solver does not model");
    const Token valueToken{value, lineNo};
    if (key == "NAME") {
      name_ = std::string(value);
    } else if (key == "COMMENT" || key == "DISPLAY_DATA_TYPE") {
      // Informative only.
    } else if (key == "NODE_COORD_TYPE") {
      const std::string type = upper(value);
      if (type != "TWOD_COORDS" && type != "NO_COORDS")
        throw cur_.error(lineNo, "NODE_COORD_TYPE " + shown(value) + " is not supported (only TWOD_COORDS)");
    } else if (key == "TYPE") {
      std::string type = upper(value);
      if (type != "CVRP") throw cur_.error(lineNo, "TYPE " + shown(value) + " is not supported (only CVRP)");
    } else if (key == "DIMENSION") {
      long long d = parseInteger(cur_, valueToken, "DIMENSION");
      // A bound on what the search can handle in its time budget (30,001-node Flanders2 is the largest we run).
      if (d < 2 || d > kMaxDimension)
        throw cur_.error(
            lineNo, "DIMENSION " + std::to_string(d) + " out of range (2 to " + std::to_string(kMaxDimension) + ")");
      dimension_ = static_cast<int>(d);
    } else if (key == "CAPACITY") {
      long long c = parseInteger(cur_, valueToken, "CAPACITY");
      if (c <= 0 || c > std::numeric_limits<int>::max() / 4)
        throw cur_.error(lineNo, "CAPACITY must be a positive integer, found " + shown(value));
      capacity_ = static_cast<int>(c);
    } else if (key == "EDGE_WEIGHT_TYPE") {
      edgeWeightType_ = upper(value);
      if (edgeWeightType_ != "EUC_2D" && edgeWeightType_ != "CEIL_2D" && edgeWeightType_ != "EXPLICIT")
        throw cur_.error(
            lineNo, "EDGE_WEIGHT_TYPE " + shown(value) + " is not supported (supported: EUC_2D, CEIL_2D, EXPLICIT)");
    } else if (key == "EDGE_WEIGHT_FORMAT") {
      std::string f = upper(value);
      // A column-wise triangle of a symmetric matrix lists the same cells as the opposite row-wise one.
      static const std::map<std::string, std::string> aliases = {
          {"FULL_MATRIX", "FULL_MATRIX"},       {"LOWER_ROW", "LOWER_ROW"},
          {"UPPER_ROW", "UPPER_ROW"},           {"LOWER_DIAG_ROW", "LOWER_DIAG_ROW"},
          {"UPPER_DIAG_ROW", "UPPER_DIAG_ROW"}, {"UPPER_COL", "LOWER_ROW"},
          {"LOWER_COL", "UPPER_ROW"},           {"UPPER_DIAG_COL", "LOWER_DIAG_ROW"},
          {"LOWER_DIAG_COL", "UPPER_DIAG_ROW"}};
      if (f == "FUNCTION") return;  // weights computed from coordinates by EDGE_WEIGHT_TYPE
      auto it = aliases.find(f);
      if (it == aliases.end()) throw cur_.error(lineNo, "EDGE_WEIGHT_FORMAT " + shown(value) + " is not supported");
      edgeWeightFormat_ = it->second;
    } else {
      throw cur_.error(lineNo, "unknown keyword " + shown(key));
    }
  }

  void requireDimension(const std::string& section, int lineNo) {
    if (dimension_ == 0) throw cur_.error(lineNo, section + " before DIMENSION");
  }

  int parseNodeId(const Token& t, const std::string& section) {
    long long id = parseInteger(cur_, t, "a node id");
    if (id < 1 || id > dimension_)
      throw cur_.error(t.line,
                       section + ": node id " + std::to_string(id) + " outside 1.." + std::to_string(dimension_));
    return static_cast<int>(id);
  }

  // The next token of a section record; a keyword or the end of the file here means a truncated section.
  Token recordToken(const std::string& section, int done, const std::string& what) {
    Token t = cur_.peekToken();
    if (t.text.empty() || looksLikeKeyword(t.text))
      throw cur_.error(t.line, section + " is truncated: " + std::to_string(done) + " of " +
                                   std::to_string(dimension_) + " records read, then " +
                                   (t.text.empty() ? std::string("end of file") : shown(t.text)) + " where " + what +
                                   " was expected");
    return cur_.nextToken();
  }

  void parseSection(const std::string& section, int lineNo) {
    auto unmodelled = unmodelledKeywords().find(section);
    if (unmodelled != unmodelledKeywords().end())
      throw cur_.error(lineNo,
                       "this file has " + unmodelled->second + ", a constraint this CVRP solver does not model");
    if (section == "NODE_COORD_SECTION" || section == "DISPLAY_DATA_SECTION") {
      requireDimension(section, lineNo);
      auto& target = section == "NODE_COORD_SECTION" ? coords_ : displayCoords_;
      target.assign(dimension_, {std::numeric_limits<double>::quiet_NaN(), 0.0});
      for (int k = 0; k < dimension_; ++k) {
        int id = parseNodeId(recordToken(section, k, "a node id"), section);
        double x = parseReal(cur_, recordToken(section, k, "an x coordinate"), "an x coordinate");
        double y = parseReal(cur_, recordToken(section, k, "a y coordinate"), "a y coordinate");
        if (!std::isnan(target[id - 1].first))
          throw cur_.error(cur_.lineNumber(), section + ": node " + std::to_string(id) + " listed twice");
        target[id - 1] = {x, y};
      }
    } else if (section == "DEMAND_SECTION") {
      requireDimension(section, lineNo);
      demand_.assign(dimension_, -1);
      for (int k = 0; k < dimension_; ++k) {
        Token idToken = recordToken(section, k, "a node id");
        int id = parseNodeId(idToken, section);
        Token qToken = recordToken(section, k, "a demand");
        long long q = parseInteger(cur_, qToken, "a demand");
        if (q < 0 || q > std::numeric_limits<int>::max() / 4)
          throw cur_.error(qToken.line, "demand of node " + std::to_string(id) + " out of range: " + std::to_string(q));
        if (demand_[id - 1] != -1)
          throw cur_.error(idToken.line, "DEMAND_SECTION: node " + std::to_string(id) + " listed twice");
        demand_[id - 1] = static_cast<int>(q);
      }
    } else if (section == "DEPOT_SECTION") {
      requireDimension(section, lineNo);
      // Ended by -1; the vrplib package writes it without, up to the next keyword or the end.
      for (;;) {
        if (const Token next = cur_.peekToken(); next.text.empty() || looksLikeKeyword(next.text)) break;
        Token t = cur_.nextToken();
        long long id = parseInteger(cur_, t, "a depot id or -1");
        if (id == -1) break;
        if (id < 1 || id > dimension_)
          throw cur_.error(t.line, "depot id " + std::to_string(id) + " outside 1.." + std::to_string(dimension_));
        if (depot_ != 0) throw cur_.error(t.line, "more than one depot: multi-depot problems are not modelled");
        depot_ = static_cast<int>(id);
      }
    } else if (section == "EDGE_WEIGHT_SECTION") {
      requireDimension(section, lineNo);
      if (edgeWeightFormat_.empty())
        throw cur_.error(lineNo, "EDGE_WEIGHT_SECTION without a matrix EDGE_WEIGHT_FORMAT before it");
      const int n = dimension_;
      if (n > kMaxExplicitDimension)
        throw cur_.error(lineNo, "an explicit matrix of " + std::to_string(n) + " nodes is too large (at most " +
                                     std::to_string(kMaxExplicitDimension) + ", 0.8 GB)");
      matrix_.assign(static_cast<std::size_t>(n) * n, std::numeric_limits<double>::quiet_NaN());
      long long done = 0;
      const long long total = matrixEntries(edgeWeightFormat_, n);
      forEachMatrixCell(edgeWeightFormat_, n, [&](int i, int j) {
        Token t = cur_.nextToken();
        if (t.text.empty() || looksLikeKeyword(t.text))
          throw cur_.error(t.line, "EDGE_WEIGHT_SECTION is truncated: " + std::to_string(done) + " of " +
                                       std::to_string(total) + " entries read");
        double w = parseReal(cur_, t, "a distance");
        if (w < 0) throw cur_.error(t.line, "negative distance " + shown(t.text));
        std::size_t a = static_cast<std::size_t>(i) * n + j, b = static_cast<std::size_t>(j) * n + i;
        if (edgeWeightFormat_ == "FULL_MATRIX") {
          matrix_[a] = w;
        } else {
          matrix_[a] = matrix_[b] = w;
        }
        ++done;
      });
      for (int i = 0; i < n; ++i) matrix_[static_cast<std::size_t>(i) * n + i] = 0.0;
      if (edgeWeightFormat_ == "FULL_MATRIX")
        for (int i = 0; i < n; ++i)
          for (int j = i + 1; j < n; ++j)
            if (matrix_[static_cast<std::size_t>(i) * n + j] != matrix_[static_cast<std::size_t>(j) * n + i])
              throw cur_.error(lineNo, "FULL_MATRIX is asymmetric (entry " + std::to_string(i + 1) + "," +
                                           std::to_string(j + 1) + "): asymmetric CVRP is not modelled");
    } else {
      throw cur_.error(lineNo, "unknown section " + shown(section));
    }
    cur_.finishLine();
  }

  Instance build() {
    const std::string& file = cur_.file();
    auto fail = [&](const std::string& m) { return inputErrorIn(file, m); };
    if (dimension_ == 0) throw fail("no DIMENSION");
    if (capacity_ == 0) throw fail("no CAPACITY");
    if (edgeWeightType_.empty()) throw fail("no EDGE_WEIGHT_TYPE");
    if (demand_.empty()) throw fail("no DEMAND_SECTION");
    const bool isExplicit = edgeWeightType_ == "EXPLICIT";
    if (isExplicit && matrix_.empty()) throw fail("EDGE_WEIGHT_TYPE EXPLICIT but no EDGE_WEIGHT_SECTION");
    if (!isExplicit && coords_.empty())
      throw fail("EDGE_WEIGHT_TYPE " + edgeWeightType_ + " but no NODE_COORD_SECTION");
    if (depot_ == 0) depot_ = 1;  // TSPLIB's default depot

    // Internal order: the depot first, then the other nodes in file order.
    const int n = dimension_;
    std::vector<int> fileIds;
    fileIds.reserve(n);
    fileIds.push_back(depot_);
    for (int id = 1; id <= n; ++id)
      if (id != depot_) fileIds.push_back(id);

    std::vector<int> demand(n);
    for (int i = 0; i < n; ++i) demand[i] = demand_[fileIds[i] - 1];
    if (demand[0] != 0) throw fail("the depot (node " + std::to_string(depot_) + ") has a non-zero demand");
    for (int i = 1; i < n; ++i)
      if (demand[i] > capacity_)
        throw fail("customer " + std::to_string(fileIds[i]) + " has demand " + std::to_string(demand[i]) +
                   " over the capacity " + std::to_string(capacity_) + ": no feasible solution exists");

    const auto& xy = coords_.empty() ? displayCoords_ : coords_;
    Eigen::Matrix<double, Eigen::Dynamic, 2> coords;
    if (!xy.empty()) {
      coords.resize(n, 2);
      for (int i = 0; i < n; ++i) coords(i, 0) = xy[fileIds[i] - 1].first, coords(i, 1) = xy[fileIds[i] - 1].second;
    }

    std::vector<double> dense;
    DistanceRule rule = DistanceRule::Explicit;
    if (isExplicit) {
      dense.resize(static_cast<std::size_t>(n) * n);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
          dense[static_cast<std::size_t>(i) * n + j] =
              matrix_[static_cast<std::size_t>(fileIds[i] - 1) * n + (fileIds[j] - 1)];
    } else if (edgeWeightType_ == "CEIL_2D") {
      rule = DistanceRule::EuclideanCeil;
    } else {
      rule = options_.roundDistances ? DistanceRule::EuclideanRounded : DistanceRule::EuclideanReal;
    }
    std::string name = name_.empty() ? file : name_;
    return Instance(name, capacity_, std::move(demand), std::move(coords), rule, std::move(dense), std::move(fileIds));
  }

  LineCursor cur_;
  ReadOptions options_;
  std::string name_, edgeWeightType_, edgeWeightFormat_;
  int dimension_ = 0, capacity_ = 0, depot_ = 0;
  std::vector<std::pair<double, double>> coords_, displayCoords_;
  std::vector<int> demand_;
  std::vector<double> matrix_;
};

}  // namespace

Instance parseCvrplib(const std::string& text, const std::string& fileName, const ReadOptions& options) {
  return Parser(text, fileName, options).parse();
}

Instance readCvrplib(const std::string& path, const ReadOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw inputErrorIn(path, "cannot open file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parseCvrplib(buffer.str(), path, options);
}

}  // namespace ails::solver
