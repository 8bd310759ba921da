add_executable(estimator main.cpp phase_output.cpp)
target_link_libraries(estimator PRIVATE gaitdds::service CLI11::CLI11)
gaitdds_set_warnings(estimator)
install(TARGETS estimator RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
