# gait_listener: what a user's own Fast DDS application needs to read gaitdds'
# estimates — the installed gaitdds types package and Fast DDS, nothing else.
# Standalone:  cmake -S examples/gait_listener -B build-listener -DCMAKE_PREFIX_PATH=<gaitdds prefix>
# In the gaitdds tree it is built against the tree's own types target.
cmake_minimum_required(VERSION 3.25)
project(gait_listener LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

if(NOT TARGET gaitdds::types)
  find_package(gaitdds 0.1 REQUIRED)
endif()
find_package(fastrtps REQUIRED)

add_executable(gait_listener main.cpp)
target_link_libraries(gait_listener PRIVATE gaitdds::types fastrtps)
target_compile_options(gait_listener PRIVATE -Wall -Wextra -Wpedantic -Wconversion -Werror)
