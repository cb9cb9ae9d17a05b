#include "app/InstancePaths.h"

#include "solver/InputError.h"

#include <cstdlib>
#include <filesystem>

namespace ails::app {
namespace fs = std::filesystem;

std::string defaultInstancesDir() {
  if (const char* env = std::getenv("AILS_INSTANCES")) return env;
  for (const char* candidate : {"../shared/instances", "../../shared/instances", "instances"})
    if (fs::exists(fs::path(candidate) / "bks.csv") || fs::exists(fs::path(candidate) / "X")) return candidate;
  return "../shared/instances";
}

std::string findInstance(const std::string& dir, const std::string& name) {
  for (const fs::path& p : {fs::path(dir) / "X" / (name + ".vrp"), fs::path(dir) / "AGS" / (name + ".vrp"),
                            fs::path(dir) / (name + ".vrp"), fs::path(name)})
    if (fs::exists(p)) return p.string();
  throw solver::InputError("instance " + name + " not found under " + dir + " (set --instances-dir)");
}

}  // namespace ails::app
