# gaitdds_service: the small DDS layer every service shares — participant and
# QoS profiles, typed readers/writers that always carry a listener, the 1 Hz
# status topic, signal handling and the common YAML configuration.
find_package(spdlog REQUIRED)
add_library(gaitdds_service
  src/calibration_policy.cpp
  src/calibration_sync.cpp
  src/dds_security.cpp
  src/dds_session.cpp
  src/participant_directory.cpp
  src/estimate_vetting.cpp
  src/host_clock.cpp
  src/inference_config.cpp
  src/inference_engine.cpp
  src/history_request_pacer.cpp
  src/periodic_task.cpp
  src/inference_service.cpp
  src/latency_window.cpp
  src/service_config.cpp
  src/service_main.cpp
  src/service_warnings.cpp
  src/shutdown_signal.cpp
  src/status_reporter.cpp
  src/topic_tap.cpp)
add_library(gaitdds::service ALIAS gaitdds_service)
target_include_directories(gaitdds_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gaitdds_service PUBLIC gaitdds::core gaitdds::types fastrtps spdlog::spdlog CLI11::CLI11
  PRIVATE OpenSSL::Crypto)
gaitdds_set_warnings(gaitdds_service)
# One compiler run per batch instead of one per file: each would parse the
# Fast DDS API, spdlog and yaml-cpp again.
set_target_properties(gaitdds_service PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 5)
