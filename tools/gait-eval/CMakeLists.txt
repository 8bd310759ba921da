add_executable(gait-eval main.cpp figure.cpp)
target_link_libraries(gait-eval PRIVATE gaitdds::offline gaitdds::tools_cli)
gaitdds_set_warnings(gait-eval)
install(TARGETS gait-eval RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
