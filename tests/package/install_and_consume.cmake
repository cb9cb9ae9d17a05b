# Installs the build into a fresh prefix, then configures, builds and runs the consumer project
# (tests/package/consumer, find_package(ails)); its solution must cost what the installed
# `ails solve` finds with the same heuristic, seed and iterations.
set(prefix ${WORK}/prefix)
set(consumer ${WORK}/consumer)
file(REMOVE_RECURSE ${prefix} ${consumer})

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix})
foreach(file include/ails/ails.h include/ails/solver/Ails.h include/ails/dsl/Frontend.h
             include/ails/loader/HeuristicLoader.h lib/libails_solver.a lib/libails_dsl.a lib/libails_loader.a
             lib/cmake/ails/ailsConfig.cmake lib/cmake/ails/ailsConfigVersion.cmake lib/cmake/ails/ailsTargets.cmake
             bin/ails bin/ails-dsl)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "not installed: ${file}")
  endif()
endforeach()
if(HAVE_JIT AND NOT EXISTS ${prefix}/lib/libails_jit.a)
  message(FATAL_ERROR "not installed: lib/libails_jit.a")
endif()

# Every header an installed header includes by its project name is installed, and none needs LLVM's.
file(GLOB_RECURSE headers RELATIVE ${prefix}/include ${prefix}/include/*.h)
foreach(header IN LISTS headers)
  file(STRINGS ${prefix}/include/${header} includes REGEX "^#include [\"<]")
  foreach(line IN LISTS includes)
    if(line MATCHES "^#include \"([^\"]+)\"" AND NOT EXISTS ${prefix}/include/ails/${CMAKE_MATCH_1})
      message(FATAL_ERROR "${header} includes ${CMAKE_MATCH_1}, which is not installed")
    endif()
    if(line MATCHES "^#include <llvm/")
      message(FATAL_ERROR "${header} needs LLVM's headers: ${line}")
    endif()
  endforeach()
endforeach()

set(configure -S ${SRC}/tests/package/consumer -B ${consumer} -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release
              -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_CXX_COMPILER=${CXX})
if(LAUNCHER)
  list(APPEND configure -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
# A sanitized build's libraries need the sanitizer runtimes in whatever links them.
if(FLAGS)
  list(APPEND configure "-DCMAKE_CXX_FLAGS=${FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${FLAGS}")
endif()
run("configuring the consumer" ${CMAKE_COMMAND} ${configure})
string(FIND "${out}" "ails 0.1 from ${prefix}/lib/cmake/ails" found)
if(found EQUAL -1)
  message(FATAL_ERROR "the consumer did not find the package in ${prefix}:\n${out}")
endif()
run("building the consumer" ${CMAKE_COMMAND} --build ${consumer})

run("the consumer" ${consumer}/consumer ${INSTANCE} ${RUIN} 300 7)
if(HAVE_JIT)
  set(backend jit)
else()
  set(backend interp)
endif()
if(NOT out MATCHES "^X-n101-k25: valid, [0-9]+ routes, cost ([0-9.]+), 300 iterations, ruin concentric, back end ${backend}\n$")
  message(FATAL_ERROR "unexpected consumer output: ${out}")
endif()
set(consumer_cost ${CMAKE_MATCH_1})

run("the installed ails solve" ${prefix}/bin/ails solve ${INSTANCE} --iterations 300 --seed 7 --ruin ${RUIN} -q --out ${WORK}/cli.sol)
file(STRINGS ${WORK}/cli.sol cost_line REGEX "^Cost ")
if(NOT cost_line STREQUAL "Cost ${consumer_cost}")
  message(FATAL_ERROR "the consumer found cost ${consumer_cost}, ails solve '${cost_line}'")
endif()
message(STATUS "${out}")
