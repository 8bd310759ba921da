find_package(CLI11 REQUIRED)

# The command line every program shares: exit code 2 on a mistake, 0 after
# --help (gaitdds/tools/command_line.hpp); tests and benchmarks use it too.
add_library(gaitdds_tools_cli INTERFACE)
add_library(gaitdds::tools_cli ALIAS gaitdds_tools_cli)
target_include_directories(gaitdds_tools_cli INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common/include)
target_link_libraries(gaitdds_tools_cli INTERFACE CLI11::CLI11)

# What more than one tool shares and no library owns (tools/common/include).
add_library(gaitdds_tools_common INTERFACE)
target_include_directories(gaitdds_tools_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common/include)
target_link_libraries(gaitdds_tools_common INTERFACE gaitdds::offline gaitdds::types)

# The recorder's MCAP sessions decoded into recordings (gait-export, gait-personalize).
add_library(gaitdds_tools_recorded_session STATIC common/src/recorded_session.cpp)
target_link_libraries(gaitdds_tools_recorded_session PUBLIC gaitdds_tools_common gaitdds::service gaitdds::offline)
gaitdds_set_warnings(gaitdds_tools_recorded_session)

# One leave-one-subject-out fold trained and scored (gait-crossval, gait-tune).
add_library(gaitdds_tools_fold_runner STATIC common/src/fold_runner.cpp)
target_include_directories(gaitdds_tools_fold_runner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common/include)
target_link_libraries(gaitdds_tools_fold_runner PUBLIC gaitdds::offline)
gaitdds_set_warnings(gaitdds_tools_fold_runner)

add_subdirectory(gait-demo)
add_subdirectory(gait-train)
add_subdirectory(gait-eval)
add_subdirectory(gait-crossval)
add_subdirectory(gait-tune)
add_subdirectory(gait-sim)
add_subdirectory(gait-label)
add_subdirectory(gait-mcu-sim)
add_subdirectory(gait-calibrate)
add_subdirectory(gait-realism)
add_subdirectory(gait-replay)
add_subdirectory(gait-export)
add_subdirectory(gait-foot-events)
add_subdirectory(gait-import)
add_subdirectory(gait-personalize)
