add_executable(gait-import main.cpp)
target_link_libraries(gait-import PRIVATE gaitdds::offline gaitdds::tools_cli)
gaitdds_set_warnings(gait-import)
install(TARGETS gait-import RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
