add_executable(gait-realism main.cpp)
target_link_libraries(gait-realism PRIVATE gaitdds::offline gaitdds::tools_cli)
gaitdds_set_warnings(gait-realism)
install(TARGETS gait-realism RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
