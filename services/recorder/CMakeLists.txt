# The recorder's file handling and configuration are a library so that unit
# tests exercise exactly what the service runs.
add_library(gaitdds_recorder
  src/recorder_config.cpp
  src/recording_files.cpp
  src/recorder.cpp)
add_library(gaitdds::recorder ALIAS gaitdds_recorder)
target_include_directories(gaitdds_recorder PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gaitdds_recorder PUBLIC gaitdds::service gaitdds::offline)  # offline: the MCAP writer
gaitdds_set_warnings(gaitdds_recorder)

add_executable(recorder main.cpp)
target_link_libraries(recorder PRIVATE gaitdds::recorder CLI11::CLI11)
gaitdds_set_warnings(recorder)
install(TARGETS recorder RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
