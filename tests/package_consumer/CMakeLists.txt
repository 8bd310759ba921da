# A tiny application outside the gaitdds tree, built against an installed
# gaitdds: proves that find_package(gaitdds) gives usable core and type targets.
cmake_minimum_required(VERSION 3.25)
project(gaitdds_package_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(gaitdds 0.1 REQUIRED)

add_executable(package_consumer main.cpp)
target_link_libraries(package_consumer PRIVATE gaitdds::core gaitdds::types)
