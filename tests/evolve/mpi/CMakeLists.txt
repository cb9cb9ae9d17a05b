add_executable(mpi_tests MessagesTest.cpp MpiTest.cpp)
target_link_libraries(mpi_tests PRIVATE ails_evolve_test_support ails_evolve_mpi GTest::gtest_main)
target_compile_definitions(mpi_tests PRIVATE MPIEXEC="${MPIEXEC_EXECUTABLE}")
add_dependencies(mpi_tests ails)
# A hang in Open MPI's own shutdown (PMIx) must fail the run, not stall it.
gtest_discover_tests(mpi_tests DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL TRUE TIMEOUT 600)
