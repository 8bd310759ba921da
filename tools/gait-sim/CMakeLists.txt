add_executable(gait-sim main.cpp)
target_link_libraries(gait-sim PRIVATE gaitdds::offline CLI11::CLI11)
gaitdds_set_warnings(gait-sim)
install(TARGETS gait-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
