add_executable(gait-realism main.cpp)
target_link_libraries(gait-realism PRIVATE gaitdds::offline CLI11::CLI11)
gaitdds_set_warnings(gait-realism)
install(TARGETS gait-realism RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
