#pragma once
// How both command lines end on an error: a user error (bad file, bad flag,
// bad .rh) prints "error: ..." and exits 2; anything else is an internal
// error, exit 3. Never a crash.

#include "solver/InputError.h"

#include <exception>
#include <iostream>

namespace ails::app {

template <class Command>
int runReportingErrors(Command command) {
  try {
    return command();
  } catch (const solver::InputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << '\n';
    return 3;
  }
}

}  // namespace ails::app
