find_package(benchmark REQUIRED)

add_executable(bench_preprocessor bench_preprocessor.cpp)
target_link_libraries(bench_preprocessor PRIVATE gaitdds::offline benchmark::benchmark)
gaitdds_set_warnings(bench_preprocessor)

add_executable(bench_inference bench_inference.cpp)
target_link_libraries(bench_inference PRIVATE gaitdds::offline benchmark::benchmark)
gaitdds_set_warnings(bench_inference)

add_executable(bench_mcu_link bench_mcu_link.cpp)
target_link_libraries(bench_mcu_link PRIVATE gaitdds::mcu_link benchmark::benchmark)
gaitdds_set_warnings(bench_mcu_link)

add_executable(train_race train_race.cpp)
target_link_libraries(train_race PRIVATE gaitdds::offline)
gaitdds_set_warnings(train_race)

# End-to-end latency (bench/latency/run.sh): its bare Fast DDS reference.
add_executable(gait-latency latency/gait_latency.cpp)
target_link_libraries(gait-latency PRIVATE gaitdds::service gaitdds::tools_cli)
gaitdds_set_warnings(gait-latency)
# ... and the floor under it: a plain UDP ping-pong at 200 Hz.
add_executable(gait-udp-floor latency/udp_floor.cpp)
target_link_libraries(gait-udp-floor PRIVATE gaitdds::service gaitdds::tools_cli)
gaitdds_set_warnings(gait-udp-floor)

add_executable(bench_warm_start bench_warm_start.cpp)
target_link_libraries(bench_warm_start PRIVATE gaitdds::sensor_bridge benchmark::benchmark)
target_include_directories(bench_warm_start PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gaitdds_set_warnings(bench_warm_start)

# Devices that come and go (bench/churn/run.sh).
add_executable(gait-churn churn/gait_churn.cpp)
target_link_libraries(gait-churn PRIVATE gaitdds::service gaitdds::offline gaitdds::tools_cli)
gaitdds_set_warnings(gait-churn)


# The soak run's accounting of what the recorder wrote (bench/soak/run.sh).
add_executable(gait-recorded-samples soak/recorded_samples.cpp)
target_link_libraries(gait-recorded-samples PRIVATE gaitdds::service gaitdds::offline gaitdds::tools_cli)
gaitdds_set_warnings(gait-recorded-samples)
