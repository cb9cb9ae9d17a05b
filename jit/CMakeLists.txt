add_library(ails_jit STATIC
  TieredOptimiser.cpp
  CodeGenerator.cpp
  CompileTier.cpp
  Jit.cpp
  Lowering.cpp
  ObjectCache.cpp
)
# The headers that include LLVM's stay out of the install: nothing the loader offers needs them.
ails_public_library(ails_jit jit PRIVATE_HEADERS CodeGenerator.h LlvmError.h Lowering.h TieredOptimiser.h)
target_include_directories(ails_jit SYSTEM PRIVATE ${LLVM_INCLUDE_DIRS})
target_compile_definitions(ails_jit PRIVATE ${LLVM_DEFINITIONS_LIST})
target_link_libraries(ails_jit PUBLIC ails_dsl PRIVATE LLVM)

# What the generated code depends on besides the program: the lowering and the
# pipelines (jit/), the front end that numbers slots, sites and fuel costs and
# the runtime ABI (dsl/), and the solver structs the code reads. Hashed at
# build time into the persistent compile cache's key (ObjectCache.h).
file(GLOB generator_sources CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/jit/*.cpp ${PROJECT_SOURCE_DIR}/jit/*.h
  ${PROJECT_SOURCE_DIR}/dsl/*.cpp ${PROJECT_SOURCE_DIR}/dsl/*.h)
list(APPEND generator_sources solver/RuinHeuristic.h solver/Random.h)
list(SORT generator_sources)
list(TRANSFORM generator_sources PREPEND ${PROJECT_SOURCE_DIR}/ OUTPUT_VARIABLE generator_paths)
set(generator_hash_header ${CMAKE_CURRENT_BINARY_DIR}/generated/jit/GeneratorHash.h)
add_custom_command(
  OUTPUT ${generator_hash_header}
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} "-DSOURCES=${generator_sources}"
          -DOUTPUT=${generator_hash_header} -P ${CMAKE_CURRENT_SOURCE_DIR}/HashGeneratorSources.cmake
  DEPENDS ${generator_paths} ${CMAKE_CURRENT_SOURCE_DIR}/HashGeneratorSources.cmake
  COMMENT "Hashing the JIT's code generator sources"
  VERBATIM)
target_sources(ails_jit PRIVATE ${generator_hash_header})
target_include_directories(ails_jit PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
