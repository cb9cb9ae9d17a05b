add_executable(dsl_fuzzer DslFuzzer.cpp)
target_link_libraries(dsl_fuzzer PRIVATE ails_loader)
target_link_options(dsl_fuzzer PRIVATE -fsanitize=fuzzer)
target_compile_definitions(dsl_fuzzer PRIVATE AILS_INSTANCES_DIR="${PROJECT_SOURCE_DIR}/instances")
