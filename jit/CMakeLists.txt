add_library(ails_jit STATIC
  TieredOptimiser.cpp
  CodeGenerator.cpp
  CompileTier.cpp
  Jit.cpp
  Lowering.cpp
)
target_include_directories(ails_jit PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(ails_jit SYSTEM PRIVATE ${LLVM_INCLUDE_DIRS})
target_compile_definitions(ails_jit PRIVATE ${LLVM_DEFINITIONS_LIST})
target_link_libraries(ails_jit PUBLIC ails_dsl PRIVATE LLVM)
