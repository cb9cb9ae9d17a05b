#include "app/RunCsv.h"

#include "solver/InputError.h"
#include "solver/SolutionIo.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace ails::app {
namespace {

const char* const kHeader =
    "arm,instance,seed,budget,budget_unit,cost,gap,feasible,checked,seconds,iterations,search_seconds,status,note";
// Before iteration budgets: every budget in seconds.
const char* const kHeaderInSeconds =
    "arm,instance,seed,budget,cost,gap,feasible,checked,seconds,iterations,search_seconds,status,note";

std::string quoted(const std::string& field) {
  if (field.find_first_of(",\"\n\r") == std::string::npos) return field;
  std::string out = "\"";
  for (char c : field) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + '"';
}

std::string number(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

// One record's fields; a quoted field may span lines. Returns false at the end of the text.
bool nextRow(const std::string& text, std::size_t& at, std::vector<std::string>& fields) {
  fields.clear();
  if (at >= text.size()) return false;
  std::string field;
  bool inQuotes = false;
  for (; at < text.size(); ++at) {
    const char c = text[at];
    if (inQuotes) {
      if (c != '"')
        field += c;
      else if (at + 1 < text.size() && text[at + 1] == '"')
        field += '"', ++at;
      else
        inQuotes = false;
    } else if (c == '"') {
      inQuotes = true;
    } else if (c == ',') {
      fields.push_back(field), field.clear();
    } else if (c == '\n') {
      ++at;
      break;
    } else if (c != '\r') {
      field += c;
    }
  }
  fields.push_back(field);
  return true;
}

template <class T>
std::optional<T> parsed(const std::string& field, const std::string& column, const std::string& where) {
  if (field.empty()) return std::nullopt;
  std::istringstream in(field);
  T value;
  if (!(in >> value) || !in.eof()) throw solver::InputError(where + ": " + column + " '" + field + "' is not a number");
  return value;
}

template <class T>
T required(const std::string& field, const std::string& column, const std::string& where) {
  const auto value = parsed<T>(field, column, where);
  if (!value) throw solver::InputError(where + ": " + column + " is empty");
  return *value;
}

}  // namespace

std::string runCsvHeader() { return kHeader; }

std::string runCsvLine(const RunRecord& r) {
  const auto optional = [](const auto& value, auto format) { return value ? format(*value) : std::string(); };
  std::ostringstream line;
  line << quoted(r.arm) << ',' << quoted(r.instance) << ',' << r.seed << ',' << number("%.6g", r.budget) << ','
       << budgetUnitName(r.budgetUnit) << ',' << optional(r.cost, solver::formatCost) << ','
       << optional(r.gap, [](double g) { return number("%.6f", g); }) << ',' << (r.feasible ? 1 : 0) << ','
       << (r.checked ? 1 : 0) << ',' << number("%.3f", r.seconds) << ','
       << optional(r.iterations, [](long long i) { return std::to_string(i); }) << ','
       << optional(r.searchSeconds, [](double s) { return number("%.3f", s); }) << ',' << statusName(r.status) << ','
       << quoted(r.note);
  return line.str();
}

std::string runCsvText(const std::vector<RunRecord>& records) {
  std::string text = runCsvHeader() + '\n';
  for (const RunRecord& r : records) text += runCsvLine(r) + '\n';
  return text;
}

void writeRunCsv(const std::string& path, const std::vector<RunRecord>& records) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary);
    if (!out) throw solver::InputError(temporary + ": cannot open for writing");
    out << runCsvText(records);
    if (!out.flush()) throw solver::InputError(temporary + ": write failed");
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) throw solver::InputError(path + ": cannot replace: " + error.message());
}

std::vector<RunRecord> readRunCsv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw solver::InputError(path + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return parseRunCsv(text.str(), path);
}

std::vector<RunRecord> parseRunCsv(const std::string& text, const std::string& fileName) {
  std::size_t at = 0;
  std::vector<std::string> f;
  std::string header;
  if (nextRow(text, at, f))
    for (std::size_t i = 0; i < f.size(); ++i) header += (i ? "," : "") + f[i];
  const bool hasUnit = header == kHeader;
  if (!hasUnit && header != kHeaderInSeconds)
    throw solver::inputErrorAt(fileName, 1, "not a comparison CSV: the header must be " + runCsvHeader());
  const std::size_t columns = hasUnit ? 14 : 13;
  std::vector<RunRecord> records;
  for (int line = 2; nextRow(text, at, f); ++line) {
    if (f.size() == 1 && f[0].empty()) continue;
    const std::string where = fileName + ":" + std::to_string(line);
    if (f.size() != columns)
      throw solver::InputError(where + ": " + std::to_string(f.size()) + " fields, " + std::to_string(columns) +
                               " expected");
    if (!hasUnit) f.insert(f.begin() + 4, budgetUnitName(BudgetUnit::Seconds));
    RunRecord r;
    r.arm = f[0];
    r.instance = f[1];
    r.seed = required<unsigned>(f[2], "seed", where);
    r.budget = required<double>(f[3], "budget", where);
    const auto unit = parseBudgetUnit(f[4]);
    if (!unit) throw solver::InputError(where + ": budget_unit '" + f[4] + "' is neither s nor iterations");
    r.budgetUnit = *unit;
    r.cost = parsed<double>(f[5], "cost", where);
    r.gap = parsed<double>(f[6], "gap", where);
    r.feasible = required<int>(f[7], "feasible", where) != 0;
    r.checked = required<int>(f[8], "checked", where) != 0;
    r.seconds = required<double>(f[9], "seconds", where);
    r.iterations = parsed<long long>(f[10], "iterations", where);
    r.searchSeconds = parsed<double>(f[11], "search_seconds", where);
    const auto status = parseStatus(f[12]);
    if (!status) throw solver::InputError(where + ": unknown status '" + f[12] + "'");
    r.status = *status;
    r.note = f[13];
    if (r.arm.empty() || r.instance.empty()) throw solver::InputError(where + ": no arm or instance");
    records.push_back(r);
  }
  return records;
}

}  // namespace ails::app
