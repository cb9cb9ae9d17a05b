#include "app/ArchivedInstances.h"

#include "app/BestKnown.h"
#include "app/InstancePaths.h"
#include "solver/InputError.h"

#include <filesystem>

namespace ails::app {
namespace fs = std::filesystem;

std::vector<evolve::TrainingInstance> namedInstances(const std::vector<std::string>& names,
                                                     const std::string& instancesDir) {
  std::vector<evolve::TrainingInstance> instances;
  for (const auto& name : names) {
    const std::string path = fs::absolute(findInstance(instancesDir, name)).string();
    const std::string stem = fs::path(path).stem().string();
    const auto bks = lookUpBestKnown(path, stem);
    if (!bks) throw solver::InputError("instance " + stem + ": no best-known cost (bks.csv or .sol beside it)");
    instances.push_back({stem, path, *bks});
  }
  return instances;
}

evolve::EvolveConfig forArchive(evolve::EvolveConfig config, const std::string& instancesDir) {
  const fs::path dir = fs::weakly_canonical(fs::absolute(instancesDir));
  for (auto& instance : config.instances) {
    const fs::path file = fs::weakly_canonical(fs::absolute(instance.path));
    const fs::path relative = file.lexically_relative(dir);
    if (!relative.empty() && *relative.begin() != "..") instance.path = relative.generic_string();
  }
  return config;
}

void resolveInstances(evolve::EvolveConfig& config, const std::string& instancesDir) {
  for (auto& instance : config.instances) {
    const fs::path stored(instance.path);
    if (stored.is_relative() && fs::exists(fs::path(instancesDir) / stored))
      instance.path = fs::absolute(fs::path(instancesDir) / stored).string();
    else if (!stored.is_absolute() || !fs::exists(stored))
      instance.path = fs::absolute(findInstance(instancesDir, instance.name)).string();
  }
}

}  // namespace ails::app
