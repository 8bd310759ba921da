add_executable(gait-crossval main.cpp fold_runner.cpp crossval_report.cpp)
target_link_libraries(gait-crossval PRIVATE gaitdds::offline gaitdds::tools_cli)
gaitdds_set_warnings(gait-crossval)
install(TARGETS gait-crossval RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
