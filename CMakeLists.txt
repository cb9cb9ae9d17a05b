cmake_minimum_required(VERSION 3.22)
project(ails-ahd VERSION 0.1 LANGUAGES C CXX)

# Only for this project's own targets (a directory scope); the libraries also require C++20 of
# whoever links them (cmake/AilsPublicLibrary.cmake).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(AILS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (top-level builds only)" OFF)
option(AILS_BUILD_TESTS "Build the tests and benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(AILS_FUZZ "Build the libFuzzer targets (clang only; see tests/fuzz/run-fuzzer.sh; top-level builds only)" OFF)
option(AILS_INSTALL "Install the libraries, headers, CMake package and command lines" ${PROJECT_IS_TOP_LEVEL})

# A project that adds this one with add_subdirectory keeps its own build type, flags and output folders.
if(PROJECT_IS_TOP_LEVEL)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  add_compile_options(-Wall -Wextra)
  if(AILS_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
  endif()
  if(AILS_FUZZ)
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
endif()

include(${PROJECT_SOURCE_DIR}/cmake/AilsPublicLibrary.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

# The JIT back end needs LLVM 16; without it the interpreter runs every heuristic.
option(AILS_WITH_JIT "Build the LLVM ORC JIT back end" ON)
if(AILS_WITH_JIT)
  find_package(LLVM 16 CONFIG PATHS /usr/lib/llvm-16/lib/cmake/llvm NO_DEFAULT_PATH)
  if(NOT LLVM_FOUND)
    message(WARNING "LLVM 16 not found: building without the JIT (heuristics run in the interpreter)")
    set(AILS_WITH_JIT OFF)
  else()
    separate_arguments(LLVM_DEFINITIONS_LIST NATIVE_COMMAND ${LLVM_DEFINITIONS})
  endif()
endif()

# MPI (Open MPI) lets `ails evolve` spread evaluations over many machines.
option(AILS_WITH_MPI "Build MPI support into ails evolve" ON)
if(AILS_WITH_MPI)
  find_package(MPI COMPONENTS C)
  if(NOT MPI_C_FOUND)
    message(WARNING "MPI not found: building ails evolve for a single machine")
    set(AILS_WITH_MPI OFF)
  endif()
endif()

add_subdirectory(stats)
add_subdirectory(solver)
add_subdirectory(dsl)
if(AILS_WITH_JIT)
  add_subdirectory(jit)
endif()
add_subdirectory(loader)
add_subdirectory(ails)
add_subdirectory(evolve)
add_subdirectory(app)

if(AILS_INSTALL)
  include(${PROJECT_SOURCE_DIR}/cmake/AilsPackage.cmake)
endif()

if(AILS_BUILD_TESTS)
  add_subdirectory(bench)
endif()
# tests/ adds tests/fuzz, the fuzz targets among its tests; a fuzz-only build adds it alone.
if(AILS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
elseif(AILS_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
