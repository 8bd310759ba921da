add_executable(gait-replay main.cpp replay_source.cpp)
target_link_libraries(gait-replay PRIVATE gaitdds::service gaitdds::offline gaitdds_tools_common gaitdds::tools_cli)
gaitdds_set_warnings(gait-replay)
install(TARGETS gait-replay RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
