add_executable(gait-sim main.cpp)
target_link_libraries(gait-sim PRIVATE gaitdds::offline gaitdds::tools_cli)
gaitdds_set_warnings(gait-sim)
install(TARGETS gait-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
