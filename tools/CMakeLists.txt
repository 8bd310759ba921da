add_subdirectory(gait-demo)
