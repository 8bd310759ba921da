# gaitdds_service: the small DDS layer every service shares — participant and
# QoS profiles, typed readers/writers that always carry a listener, the 1 Hz
# status topic, signal handling and the common YAML configuration.
find_package(spdlog REQUIRED)
add_library(gaitdds_service
  src/calibration_sync.cpp
  src/dds_session.cpp
  src/estimate_status.cpp
  src/host_clock.cpp
  src/inference_config.cpp
  src/latency_window.cpp
  src/service_config.cpp
  src/shutdown_signal.cpp
  src/status_reporter.cpp)
add_library(gaitdds::service ALIAS gaitdds_service)
target_include_directories(gaitdds_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gaitdds_service PUBLIC gaitdds::core gaitdds::types fastrtps spdlog::spdlog)
gaitdds_set_warnings(gaitdds_service)
# Everything built on this library (services, DDS tools, their tests) shares
# one precompiled header of CLI11, spdlog, yaml-cpp, Eigen and the Fast DDS API.
gaitdds_add_pch_donor(service LINK gaitdds::core gaitdds::types fastrtps spdlog::spdlog CLI11::CLI11
  HEADERS <CLI/CLI.hpp> <spdlog/spdlog.h> <yaml-cpp/yaml.h> <Eigen/Dense> <gaitdds/msg/gaitddsPubSubTypes.h>
          <fastdds/dds/domain/DomainParticipant.hpp> <fastdds/dds/domain/DomainParticipantFactory.hpp>
          <fastdds/dds/publisher/DataWriter.hpp> <fastdds/dds/publisher/Publisher.hpp>
          <fastdds/dds/subscriber/DataReader.hpp> <fastdds/dds/subscriber/DataReaderListener.hpp>
          <fastdds/dds/subscriber/SampleInfo.hpp> <fastdds/dds/subscriber/Subscriber.hpp>
          <fastdds/dds/topic/Topic.hpp>)
gaitdds_use_pch(gaitdds_service service)
