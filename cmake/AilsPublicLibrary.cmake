# A library of the installed package (find_package(ails)): ails::NAME from the install and, when
# this project is added with add_subdirectory, as an alias of TARGET. Its headers, but for
# PRIVATE_HEADERS (those that need headers the install lacks, e.g. LLVM's), go to
# include/ails/FOLDER/; include/ and include/ails/ are both on the include path, so a consumer
# writes <ails/solver/Ails.h> and the installed headers still find each other as "solver/X.h".
include(GNUInstallDirs)

function(ails_public_library target name)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "PRIVATE_HEADERS")
  add_library(ails::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/ails>)
  if(AILS_INSTALL)
    install(TARGETS ${target} EXPORT ailsTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
    file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
    set(excluded)
    foreach(header IN LISTS arg_PRIVATE_HEADERS)
      list(APPEND excluded PATTERN ${header} EXCLUDE)
    endforeach()
    install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ails/${folder}
            FILES_MATCHING PATTERN "*.h" ${excluded})
  endif()
endfunction()
