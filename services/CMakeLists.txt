add_subdirectory(common)
add_subdirectory(estimator)
add_subdirectory(classifier)
add_subdirectory(sensor_bridge)
