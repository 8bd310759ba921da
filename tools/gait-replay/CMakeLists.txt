add_executable(gait-replay main.cpp replay_source.cpp)
target_link_libraries(gait-replay PRIVATE gaitdds::service CLI11::CLI11)
gaitdds_set_warnings(gait-replay)
install(TARGETS gait-replay RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
