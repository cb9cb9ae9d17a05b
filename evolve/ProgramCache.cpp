#include "evolve/ProgramCache.h"

#include "evolve/ContentHash.h"
#include "loader/HeuristicLoader.h"
#include "loader/ProgramLoader.h"
#include "solver/InputError.h"

#include <algorithm>

namespace ails::evolve {

ProgramCache::ProgramCache(loader::Backend backend, std::size_t compiledLimit)
    : backend_(backend), compiledLimit_(std::max<std::size_t>(1, compiledLimit)) {}

std::shared_ptr<const dsl::CheckedProgram> ProgramCache::program(std::uint64_t hash, const CandidateSource* source) {
  CandidateSource text;
  {
    std::lock_guard lock(mutex_);
    if (source) sources_.emplace(hash, *source);
    if (auto it = compiled_.find(hash); it != compiled_.end()) {
      recency_.splice(recency_.begin(), recency_, it->second.recency);
      return it->second.program;
    }
    auto known = sources_.find(hash);
    if (known == sources_.end())
      throw solver::InputError("no source was sent for candidate hash " + std::to_string(hash));
    text = known->second;
  }
  // Checked and compiled outside the lock: other threads' runs go on meanwhile.
  auto checked = loader::checkSource(text.text, text.fileName);
  if (contentHash(checked->canonical) != hash)
    throw solver::InputError("the candidate's source does not have the hash it was sent with (" + std::to_string(hash) +
                             ")");
  std::shared_ptr<dsl::Executable> pinned = loader::makeExecutable(checked, backend_);
  std::lock_guard lock(mutex_);
  if (auto it = compiled_.find(hash); it != compiled_.end()) return it->second.program;  // another thread was first
  recency_.push_front(hash);
  compiled_.emplace(hash, Compiled{checked, std::move(pinned), recency_.begin()});
  while (compiled_.size() > compiledLimit_) {
    compiled_.erase(recency_.back());
    recency_.pop_back();
  }
  return checked;
}

}  // namespace ails::evolve
