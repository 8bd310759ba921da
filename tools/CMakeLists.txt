find_package(CLI11 REQUIRED)

# What more than one tool shares and no library owns (tools/common/include).
add_library(gaitdds_tools_common INTERFACE)
target_include_directories(gaitdds_tools_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common/include)
target_link_libraries(gaitdds_tools_common INTERFACE gaitdds::offline gaitdds::types)

add_subdirectory(gait-demo)
add_subdirectory(gait-train)
add_subdirectory(gait-eval)
add_subdirectory(gait-sim)
add_subdirectory(gait-label)
add_subdirectory(gait-mcu-sim)
add_subdirectory(gait-calibrate)
add_subdirectory(gait-realism)
add_subdirectory(gait-replay)
add_subdirectory(gait-export)
add_subdirectory(gait-foot-events)
add_subdirectory(gait-import)
