#include "app/ArchivedInstances.h"

#include "app/InstancePaths.h"

#include <filesystem>

namespace ails::app {
namespace fs = std::filesystem;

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
