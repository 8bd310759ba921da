add_executable(gait-foot-events main.cpp)
target_link_libraries(gait-foot-events PRIVATE gaitdds::offline gaitdds::tools_cli)
gaitdds_set_warnings(gait-foot-events)
install(TARGETS gait-foot-events RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
