# Turning .rh text, built-in names, parameter settings and a back-end choice
# into runnable heuristics: for app/, evolve/, bench/ and the tests.
add_library(ails_loader STATIC
  Backend.cpp
  HeuristicLoader.cpp
  ParameterBinding.cpp
  ProgramLoader.cpp
  RuinSpec.cpp
)
target_include_directories(ails_loader PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ails_loader PUBLIC ails_dsl)
if(AILS_WITH_JIT)
  target_link_libraries(ails_loader PUBLIC ails_jit)
  target_compile_definitions(ails_loader PUBLIC AILS_HAVE_JIT)
endif()
