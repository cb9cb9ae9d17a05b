#include "loader/ProgramLoader.h"

#include "solver/InputError.h"

#include <filesystem>
#include <fstream>

namespace ails::loader {

dsl::SourceFile readHeuristicSource(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
    throw solver::inputErrorIn(path, std::filesystem::exists(path, error) ? "not a regular file" : "no such file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw solver::inputErrorIn(path, "cannot open the heuristic file");
  std::string text;
  text.resize(dsl::kMaxSourceBytes + 1);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  return dsl::SourceFile(path, std::move(text), error ? 0 : size);
}

std::string readHeuristicFile(const std::string& path) {
  dsl::SourceFile file = readHeuristicSource(path);
  dsl::Diagnostics diagnostics;
  if (!dsl::checkSize(file, diagnostics)) throw solver::inputErrorIn(path, diagnostics.list().front().message);
  return file.text();
}

std::shared_ptr<const dsl::CheckedProgram> checkProgram(const dsl::SourceFile& file) {
  dsl::Diagnostics diagnostics;
  auto program = dsl::compileFrontEnd(file, diagnostics);
  if (!program) {
    std::string rendered = dsl::renderText(file, diagnostics);
    if (!rendered.empty() && rendered.back() == '\n') rendered.pop_back();
    const int line = diagnostics.list().empty() ? 0 : file.locate(diagnostics.list().front().range.begin).line;
    throw solver::InputError::withText(
        std::to_string(diagnostics.size()) + " error(s) in " + file.name() + "\n" + rendered, file.name(), line);
  }
  return program;
}

std::shared_ptr<const dsl::CheckedProgram> checkSource(const std::string& source, const std::string& name) {
  return checkProgram(dsl::SourceFile(name, source));
}

std::shared_ptr<const dsl::CheckedProgram> loadProgram(const std::string& path) {
  return checkProgram(readHeuristicSource(path));
}

}  // namespace ails::loader
