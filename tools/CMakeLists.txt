find_package(CLI11 REQUIRED)
# The DDS-free tools share one precompiled header (the DDS tools use the
# services' one, made in services/common).
gaitdds_add_pch_donor(tool LINK gaitdds::core CLI11::CLI11 HEADERS <CLI/CLI.hpp> <Eigen/Dense>)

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
