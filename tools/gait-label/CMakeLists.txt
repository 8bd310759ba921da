add_executable(gait-label main.cpp)
target_link_libraries(gait-label PRIVATE gaitdds::offline gaitdds::tools_cli)
gaitdds_set_warnings(gait-label)
install(TARGETS gait-label RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
