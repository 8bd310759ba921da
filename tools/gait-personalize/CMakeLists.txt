add_executable(gait-personalize main.cpp)
target_link_libraries(gait-personalize PRIVATE gaitdds_tools_recorded_session gaitdds::tools_cli)
gaitdds_set_warnings(gait-personalize)
install(TARGETS gait-personalize RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
