find_package(CLI11 REQUIRED)

add_subdirectory(gait-demo)
add_subdirectory(gait-train)
add_subdirectory(gait-eval)
add_subdirectory(gait-sim)
add_subdirectory(gait-label)
add_subdirectory(gait-mcu-sim)
add_subdirectory(gait-calibrate)
