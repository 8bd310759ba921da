add_executable(classifier main.cpp mode_output.cpp)
target_link_libraries(classifier PRIVATE gaitdds::service CLI11::CLI11)
gaitdds_set_warnings(classifier)
install(TARGETS classifier RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
