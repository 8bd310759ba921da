add_executable(gait-export main.cpp)
target_link_libraries(gait-export PRIVATE gaitdds_tools_recorded_session gaitdds::tools_cli)
gaitdds_set_warnings(gait-export)
install(TARGETS gait-export RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
