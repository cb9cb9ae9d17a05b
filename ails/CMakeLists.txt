# The facade <ails/ails.h> as the target ails::ails: the solver and the heuristic loader in one.
add_library(ails_facade INTERFACE)
add_library(ails::ails ALIAS ails_facade)
set_target_properties(ails_facade PROPERTIES EXPORT_NAME ails)
target_link_libraries(ails_facade INTERFACE ails_loader)
if(AILS_INSTALL)
  install(TARGETS ails_facade EXPORT ailsTargets)
  install(FILES ails.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ails)
endif()
