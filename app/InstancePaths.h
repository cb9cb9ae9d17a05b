#pragma once
// Where the benchmark instances are, and a named instance within them.

#include <string>

namespace ails::app {

// $AILS_INSTANCES, else the first of ../shared/instances, ../../shared/instances, instances that exists.
std::string defaultInstancesDir();
// `name` as DIR/X/name.vrp, DIR/AGS/name.vrp, DIR/name.vrp or a path; throws InputError.
std::string findInstance(const std::string& dir, const std::string& name);

}  // namespace ails::app
