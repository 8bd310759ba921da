
add_executable(gait-demo main.cpp)
target_link_libraries(gait-demo PRIVATE gaitdds_tool_support CLI11::CLI11)
gaitdds_set_warnings(gait-demo)
install(TARGETS gait-demo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
