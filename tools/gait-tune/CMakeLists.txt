add_executable(gait-tune main.cpp search.cpp trial_config.cpp)
target_link_libraries(gait-tune PRIVATE gaitdds_tools_fold_runner gaitdds::tools_cli)
gaitdds_set_warnings(gait-tune)
install(TARGETS gait-tune RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
