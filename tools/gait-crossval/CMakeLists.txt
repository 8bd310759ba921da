add_executable(gait-crossval main.cpp crossval_report.cpp)
target_link_libraries(gait-crossval PRIVATE gaitdds_tools_fold_runner gaitdds::tools_cli)
gaitdds_set_warnings(gait-crossval)
install(TARGETS gait-crossval RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
