add_executable(gait-mcu-sim main.cpp downlink_monitor.cpp uplink_streamer.cpp)
target_link_libraries(gait-mcu-sim PRIVATE gaitdds::mcu_link gaitdds::offline gaitdds::tools_cli)
gaitdds_set_warnings(gait-mcu-sim)
install(TARGETS gait-mcu-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
