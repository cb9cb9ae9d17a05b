#pragma once
// The CSV of a side-by-side comparison, one line per run:
//   arm,instance,seed,budget,budget_unit,cost,gap,feasible,checked,seconds,iterations,search_seconds,status,note
// budget_unit is "s" or "iterations". Unknown values are empty; fields with a comma, quote or line
// break are quoted. CSVs written before iteration budgets, without budget_unit, are read as seconds.

#include "app/RunRecord.h"

#include <string>
#include <vector>

namespace ails::app {

std::string runCsvHeader();
std::string runCsvLine(const RunRecord& record);
// The header and a line per record.
std::string runCsvText(const std::vector<RunRecord>& records);
// Writes a temporary file beside `path` and renames it, so an interrupted write
// never leaves half a file; throws InputError when it cannot.
void writeRunCsv(const std::string& path, const std::vector<RunRecord>& records);
// Throws InputError with file and line for anything it cannot read.
std::vector<RunRecord> readRunCsv(const std::string& path);
std::vector<RunRecord> parseRunCsv(const std::string& text, const std::string& fileName);

}  // namespace ails::app
