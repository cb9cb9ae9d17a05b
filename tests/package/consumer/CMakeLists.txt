# A program that uses the installed library, as the README's "Use as a C++ library" shows.
cmake_minimum_required(VERSION 3.22)
project(ails_consumer LANGUAGES CXX)

find_package(ails 0.1 REQUIRED)
message(STATUS "ails ${ails_VERSION} from ${ails_DIR}, JIT ${ails_WITH_JIT}")

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ails::ails)
