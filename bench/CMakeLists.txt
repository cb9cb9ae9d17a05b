find_package(benchmark REQUIRED)

add_executable(ruin_benchmark RuinBenchmark.cpp)
target_link_libraries(ruin_benchmark PRIVATE ails_version ails_loader benchmark::benchmark)
target_compile_definitions(ruin_benchmark PRIVATE AILS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(AILS_WITH_JIT)
  add_executable(jit_compile_benchmark JitCompileBenchmark.cpp)
  target_link_libraries(jit_compile_benchmark PRIVATE ails_version ails_loader ails_jit)
  target_compile_definitions(jit_compile_benchmark PRIVATE AILS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

add_executable(evolve_scaling_simulation EvolveScalingSimulation.cpp)
target_link_libraries(evolve_scaling_simulation PRIVATE ails_evolve ails_version CLI11::CLI11)

add_executable(setup_benchmark SetupBenchmark.cpp)
target_link_libraries(setup_benchmark PRIVATE ails_version ails_solver)

add_executable(fuel_benchmark FuelBenchmark.cpp)
target_link_libraries(fuel_benchmark PRIVATE ails_version ails_loader)

if(AILS_WITH_JIT)
  add_executable(limits_benchmark LimitsBenchmark.cpp)
  target_link_libraries(limits_benchmark PRIVATE ails_version ails_loader ails_jit)
  target_compile_definitions(limits_benchmark PRIVATE AILS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
