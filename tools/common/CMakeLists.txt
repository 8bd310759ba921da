# Code shared by the command-line tools (and their tests and benchmarks).
add_library(gaitdds_tool_support STATIC synthetic_walk.cpp)
target_include_directories(gaitdds_tool_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gaitdds_tool_support PUBLIC gaitdds::core)
gaitdds_set_warnings(gaitdds_tool_support)
