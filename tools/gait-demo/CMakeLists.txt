find_package(CLI11 REQUIRED)

add_executable(gait-demo main.cpp synthetic_walk.cpp)
target_link_libraries(gait-demo PRIVATE gaitdds::core CLI11::CLI11)
gaitdds_set_warnings(gait-demo)
install(TARGETS gait-demo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
