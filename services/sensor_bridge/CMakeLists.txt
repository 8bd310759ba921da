# The bridge logic is a library so that tests (and the offline check of the
# end-to-end test) use exactly the conversion and downlink rules it runs.
add_library(gaitdds_sensor_bridge
  src/bridge_config.cpp
  src/downlink_gate.cpp
  src/estimate_writers.cpp
  src/imu_history_store.cpp
  src/imu_publisher.cpp
  src/press_placement.cpp
  src/sensor_bridge.cpp
  src/uplink_checker.cpp)
add_library(gaitdds::sensor_bridge ALIAS gaitdds_sensor_bridge)
target_include_directories(gaitdds_sensor_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gaitdds_sensor_bridge PUBLIC gaitdds::service gaitdds::mcu_link)
gaitdds_set_warnings(gaitdds_sensor_bridge)
set_target_properties(gaitdds_sensor_bridge PROPERTIES UNITY_BUILD ON)  # one compiler run: they parse Fast DDS

add_executable(sensor_bridge main.cpp)
target_link_libraries(sensor_bridge PRIVATE gaitdds::sensor_bridge CLI11::CLI11)
gaitdds_set_warnings(sensor_bridge)
install(TARGETS sensor_bridge RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
