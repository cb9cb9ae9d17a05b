# The installed package and the project added with add_subdirectory, each as a CMake script.
if(AILS_WITH_JIT)
  set(HAVE_JIT ON)
else()
  set(HAVE_JIT OFF)
endif()
if(AILS_SANITIZE)
  set(SANITIZER_FLAGS "-fsanitize=address,undefined -fno-omit-frame-pointer")
endif()

if(AILS_INSTALL)
  add_test(NAME package.install_and_consume
    COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}
            "-DGENERATOR=${CMAKE_GENERATOR}" -DCXX=${CMAKE_CXX_COMPILER} "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
            "-DFLAGS=${SANITIZER_FLAGS}" -DHAVE_JIT=${HAVE_JIT}
            -DINSTANCE=${PROJECT_SOURCE_DIR}/instances/X-n101-k25.vrp -DRUIN=${PROJECT_SOURCE_DIR}/heuristics/concentric.rh
            -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
  set_tests_properties(package.install_and_consume PROPERTIES TIMEOUT 300)
endif()
add_test(NAME package.add_subdirectory_keeps_parent_settings
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}
          "-DGENERATOR=${CMAKE_GENERATOR}" -DHAVE_JIT=${HAVE_JIT}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/configure_embedding.cmake)
set_tests_properties(package.add_subdirectory_keeps_parent_settings PROPERTIES TIMEOUT 300)
