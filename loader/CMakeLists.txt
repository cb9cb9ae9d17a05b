# Turning .rh text, built-in names, parameter settings and a back-end choice
# into runnable heuristics: for app/, evolve/, bench/ and the tests.
add_library(ails_loader STATIC
  Backend.cpp
  HeuristicLoader.cpp
  ParameterBinding.cpp
  ProgramLoader.cpp
  RuinSpec.cpp
)
ails_public_library(ails_loader loader)
target_link_libraries(ails_loader PUBLIC ails_dsl)
if(AILS_WITH_JIT)
  target_link_libraries(ails_loader PUBLIC ails_jit)
  target_compile_definitions(ails_loader PUBLIC AILS_HAVE_JIT)
endif()
