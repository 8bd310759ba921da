add_executable(gait-train main.cpp learning_curve.cpp)
target_link_libraries(gait-train PRIVATE gaitdds::offline gaitdds::tools_cli)
gaitdds_set_warnings(gait-train)
install(TARGETS gait-train RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
