add_executable(gait-calibrate main.cpp)
target_link_libraries(gait-calibrate PRIVATE gaitdds::offline gaitdds::tools_cli)
gaitdds_set_warnings(gait-calibrate)
install(TARGETS gait-calibrate RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
