find_package(benchmark REQUIRED)

add_executable(bench_preprocessor bench_preprocessor.cpp)
target_link_libraries(bench_preprocessor PRIVATE gaitdds::core benchmark::benchmark)
gaitdds_set_warnings(bench_preprocessor)
