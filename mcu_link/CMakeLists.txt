# gaitdds_mcu_link: the byte protocol between the prosthesis MCU and the sensor
# bridge (docs/mcu-protocol.md) and the links it runs over. No DDS in it: the
# sensor bridge and gait-mcu-sim (the MCU's stand-in) both build on it.
add_library(gaitdds_mcu_link
  src/cobs.cpp
  src/frame_codec.cpp
  src/link_key.cpp
  src/invalid_reasons.cpp
  src/serial_link.cpp
  src/udp_link.cpp
  src/pseudo_terminal.cpp
  src/raw_units.cpp)
add_library(gaitdds::mcu_link ALIAS gaitdds_mcu_link)
set_target_properties(gaitdds_mcu_link PROPERTIES EXPORT_NAME mcu_link POSITION_INDEPENDENT_CODE ON)
target_include_directories(gaitdds_mcu_link PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(gaitdds_mcu_link PUBLIC gaitdds::core PRIVATE OpenSSL::Crypto)
gaitdds_set_warnings(gaitdds_mcu_link)
set_target_properties(gaitdds_mcu_link PROPERTIES UNITY_BUILD ON)  # eight small files, one compiler run
