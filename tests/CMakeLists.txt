find_package(GTest REQUIRED)
include(GoogleTest)

# Core algorithms: no DDS participant anywhere in these.
add_executable(gaitdds_core_tests
  unit/test_filters.cpp
  unit/test_force_labels.cpp
  unit/test_personalization.cpp
  unit/test_feature_config.cpp
  unit/test_feature_window.cpp
  unit/test_gait_phase.cpp
  unit/test_model_file.cpp
  unit/test_mounting.cpp
  unit/test_nn_gradients.cpp
  unit/test_nn_training.cpp
  unit/test_augmentation.cpp
  unit/test_normalization.cpp
  unit/test_preprocessor.cpp
  unit/test_recording.cpp
  unit/test_simulator.cpp
  unit/test_performance_helpers.cpp
  unit/test_online_pipeline.cpp
  unit/test_calibration_file.cpp
  unit/test_stride_curves.cpp
  unit/test_hugadb.cpp
  unit/test_svg_figure.cpp
  unit/test_offline_tables.cpp
  unit/test_cross_validation.cpp
  unit/test_mcap.cpp
  unit/test_foot_imu_events.cpp
  unit/test_resample.cpp
  unit/test_hugadb_import.cpp
  unit/test_scores.cpp
  unit/test_mode_slope_fusion.cpp
  unit/test_dataset.cpp
  unit/test_atomic_file.cpp
  unit/test_estimate_checks.cpp
  unit/test_output_smoother.cpp
  unit/test_train_config.cpp
  unit/test_tuning.cpp)
target_link_libraries(gaitdds_core_tests PRIVATE gaitdds::offline GTest::gtest_main)
target_compile_definitions(gaitdds_core_tests PRIVATE GAITDDS_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
                                                      GAITDDS_MODELS_DIR="${PROJECT_SOURCE_DIR}/models/sim")
gaitdds_set_warnings(gaitdds_core_tests)
# GoogleTest and Eigen once per eight test files (as core/CMakeLists.txt).
# A fixture in a test file's anonymous namespace is fine in a unity batch;
# GCC's -Wsubobject-linkage only sees that the file was #included.
set_target_properties(gaitdds_core_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
target_compile_options(gaitdds_core_tests PRIVATE -Wno-subobject-linkage)
gtest_discover_tests(gaitdds_core_tests DISCOVERY_MODE PRE_TEST)

# Generated topic types: CDR round trips and instance keys.
add_executable(gaitdds_types_tests unit/test_topic_types.cpp)
target_link_libraries(gaitdds_types_tests PRIVATE gaitdds::types gaitdds::core GTest::gtest_main)
gaitdds_set_warnings(gaitdds_types_tests)
gtest_discover_tests(gaitdds_types_tests DISCOVERY_MODE PRE_TEST)

# Whole-repository checks, once per suite run (the sanitizer build skips them).
if(NOT GAITDDS_SANITIZE)
  add_test(NAME package.find_package_from_install
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package_consumer/run.sh ${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/package_consumer)
  add_test(NAME repository.clang_format
    COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format.sh)
  add_test(NAME repository.layers
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layers.sh ${PROJECT_SOURCE_DIR})
  # Two libFuzzer targets, each its own clang build with ASan and UBSan: the
  # MCU frame decoder, and the estimate path from IMU frames to the downlink
  # (the models, the generated types and walk seeds from this build). Each
  # runs its committed corpus, then 20 s of new inputs (longer by hand:
  # tests/fuzz/run.sh).
  add_test(NAME fuzz.mcu_frame_decoder
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run.sh frame_decoder ${CMAKE_CURRENT_BINARY_DIR}/fuzz-work 20)
  add_executable(make_estimate_path_seeds fuzz/make_estimate_path_seeds.cpp)
  target_link_libraries(make_estimate_path_seeds PRIVATE gaitdds::offline gaitdds::mcu_link)
  gaitdds_set_warnings(make_estimate_path_seeds)
  add_test(NAME fuzz.estimate_path
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run.sh estimate_path ${CMAKE_CURRENT_BINARY_DIR}/fuzz-estimate-path 20)
  set_tests_properties(fuzz.estimate_path PROPERTIES ENVIRONMENT
    "GAITDDS_BUILD_DIR=${PROJECT_BINARY_DIR};GAITDDS_SEED_TOOL=$<TARGET_FILE:make_estimate_path_seeds>")
  # Never beside the timing-sensitive integration tests: the build and the
  # fuzzing keep both cores busy.
  set_tests_properties(fuzz.mcu_frame_decoder fuzz.estimate_path PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 400
                       RESOURCE_LOCK realtime_pipeline)
endif()

# Command-line tools, end to end (training, evaluation, bad configurations, Ctrl-C).
# The documented MCU link frames, checked by an implementation that is not gaitdds'.
add_test(NAME protocol.mcu_link_vectors
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/unit/mcu_link_vectors.py ${PROJECT_SOURCE_DIR}/docs/mcu-protocol.md)
add_test(NAME tools.train_and_evaluate
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/train_and_evaluate.sh $<TARGET_FILE_DIR:gait-train>/..
          ${CMAKE_CURRENT_BINARY_DIR}/tools-work)
add_test(NAME tools.crossval
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/crossval.sh $<TARGET_FILE_DIR:gait-crossval>/.. ${CMAKE_CURRENT_BINARY_DIR}/crossval-work)
# It trains two folds at once (--jobs 2): next to it, the real-time pipeline tests got a third of a core
# under the sanitizers, and answered samples too late (invalid) or not at all: ctest runs it alone.
set_tests_properties(tools.crossval PROPERTIES PROCESSORS 2)
add_test(NAME tools.tune
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/tune.sh $<TARGET_FILE_DIR:gait-tune>/.. ${CMAKE_CURRENT_BINARY_DIR}/tune-work)
set_tests_properties(tools.tune PROPERTIES PROCESSORS 2)  # two folds at once, as tools.crossval
add_test(NAME tools.gait_sim
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/gait_sim.sh $<TARGET_FILE_DIR:gait-sim>/.. ${CMAKE_CURRENT_BINARY_DIR}/gait-sim-work)
# Real data lives beside the repository (../shared/data), never in it.
set(GAITDDS_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "real recordings for tests")
add_test(NAME tools.gait_realism_hugadb
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/gait_realism.sh $<TARGET_FILE_DIR:gait-realism>/..
          ${CMAKE_CURRENT_BINARY_DIR}/gait-realism-work ${GAITDDS_SHARED_DATA_DIR}/hugadb)
set_tests_properties(tools.gait_realism_hugadb PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME tools.gait_foot_events_ipol
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/gait_foot_events.sh $<TARGET_FILE_DIR:gait-foot-events>/..
          ${CMAKE_CURRENT_BINARY_DIR}/gait-foot-events-work ${GAITDDS_SHARED_DATA_DIR}/ipol-foot-events)
set_tests_properties(tools.gait_foot_events_ipol PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME tools.gait_import_hugadb
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/gait_import.sh $<TARGET_FILE_DIR:gait-import>/..
          ${CMAKE_CURRENT_BINARY_DIR}/gait-import-work ${GAITDDS_SHARED_DATA_DIR}/hugadb
          ${PROJECT_SOURCE_DIR}/models/hugadb)
set_tests_properties(tools.gait_import_hugadb PROPERTIES SKIP_RETURN_CODE 77)

# The MCU link: protocol, units, and real pseudo-terminals and loopback sockets.
add_executable(gaitdds_mcu_link_tests unit/test_mcu_protocol.cpp unit/test_mcu_links.cpp unit/test_mcu_link_auth.cpp)
target_link_libraries(gaitdds_mcu_link_tests PRIVATE gaitdds::mcu_link GTest::gtest_main)
gaitdds_set_warnings(gaitdds_mcu_link_tests)
gtest_discover_tests(gaitdds_mcu_link_tests DISCOVERY_MODE PRE_TEST)

# The services' logic that needs no running peer: downlink rules, configuration
# files, QoS profiles (these do create a participant, on a private domain).
add_executable(gaitdds_service_tests unit/test_downlink_gate.cpp unit/test_estimate_writers.cpp unit/test_uplink_checker.cpp
                                     unit/test_inference_engine.cpp unit/test_service_config.cpp
                                     unit/test_participant_directory.cpp
                                     unit/test_qos_profiles.cpp unit/test_recorder.cpp unit/test_device_churn_dds.cpp
                                     unit/test_bundle_writer.cpp
                                     unit/test_estimate_path_property.cpp
                                     # the services' outputs, as they run in the estimator and the classifier
                                     ${PROJECT_SOURCE_DIR}/services/estimator/src/phase_output.cpp
                                     ${PROJECT_SOURCE_DIR}/services/classifier/src/mode_output.cpp)
target_include_directories(gaitdds_service_tests PRIVATE ${PROJECT_SOURCE_DIR}/services/estimator/include
                                                         ${PROJECT_SOURCE_DIR}/services/classifier/include)
target_link_libraries(gaitdds_service_tests PRIVATE gaitdds::sensor_bridge gaitdds::recorder GTest::gtest_main)
target_compile_definitions(gaitdds_service_tests PRIVATE GAITDDS_DEPLOY_DIR="${PROJECT_SOURCE_DIR}/deploy"
                                                         GAITDDS_MODELS_DIR="${PROJECT_SOURCE_DIR}/models/sim")
gaitdds_set_warnings(gaitdds_service_tests)
# The tests of one DdsSuite share its DDS domain: two at once would read each other's samples.
gtest_discover_tests(gaitdds_service_tests DISCOVERY_MODE PRE_TEST PROPERTIES RESOURCE_LOCK gaitdds_service_tests_domains)

# The live view's protocol, client queues, files and configuration, and its
# server end to end over real sockets (HTTP, the WebSocket handshake, frames).
add_executable(gaitdds_live_view_tests unit/test_live_view.cpp unit/test_live_view_server.cpp)
target_link_libraries(gaitdds_live_view_tests PRIVATE gaitdds::live_view GTest::gtest_main)
target_compile_definitions(gaitdds_live_view_tests PRIVATE GAITDDS_DEPLOY_DIR="${PROJECT_SOURCE_DIR}/deploy")
gaitdds_set_warnings(gaitdds_live_view_tests)
gtest_discover_tests(gaitdds_live_view_tests DISCOVERY_MODE PRE_TEST)

# Another vendor's DDS reading gaitdds' topics (integration.other_dds_apps,
# integration.security_interop); without cyclonedds-dev those tests skip. The
# sanitizer build, which leaves both tests out, does not build it.
find_package(CycloneDDS QUIET)
if(CycloneDDS_FOUND AND NOT GAITDDS_SANITIZE)
  add_subdirectory(interop/cyclonedds)
endif()

# Separate processes over a pseudo-terminal and DDS (each test on its own domain).
add_executable(check_downlink integration/check_downlink.cpp)
target_link_libraries(check_downlink PRIVATE gaitdds::sensor_bridge gaitdds::offline gaitdds::tools_cli)
gaitdds_set_warnings(check_downlink)
add_executable(forger integration/forger.cpp)
target_link_libraries(forger PRIVATE gaitdds::service gaitdds::tools_cli)
gaitdds_set_warnings(forger)
add_executable(delay_link integration/delay_link.cpp)
target_link_libraries(delay_link PRIVATE gaitdds::tools_cli)
gaitdds_set_warnings(delay_link)
add_executable(check_recording integration/check_recording.cpp)
target_link_libraries(check_recording PRIVATE gaitdds::service gaitdds::offline gaitdds::tools_cli)
gaitdds_set_warnings(check_recording)
set(integration_tests streaming_equals_batch estimator_restart bridge_faults serial_reconnect udp_link
                      malformed_inputs online_calibration replay_record sample_rate security_identities
                      real_data_models batch_topics)
# The deployment tests (launcher, network namespaces, discovery server, other
# vendors' DDS, attackers on the network, lossy and delaying networks, clock steps) run the same service code as those
# above and add supervision, the network and its timing: the sanitizer build, whose services run 2-3x
# slower, leaves them out (it would test the VM's timing, not more code; and ASan must be the first
# preloaded library, which libfaketime would not let it be).
if(NOT GAITDDS_SANITIZE)
  list(APPEND integration_tests launch_supervision launch_priorities link_cut discovery_server other_dds_apps security_forgery
                                bridge_second_line security_capture security_interop lossy_network network_jitter clock_steps
                                personalize device_churn)
endif()
foreach(test ${integration_tests})
  add_test(NAME integration.${test}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/${test}.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${test})
  set_tests_properties(integration.${test} PROPERTIES TIMEOUT 180 RESOURCE_LOCK realtime_pipeline
                       SKIP_RETURN_CODE 77)
  if(GAITDDS_SANITIZE)  # the scripts may lighten their load for the slower services
    set_tests_properties(integration.${test} PROPERTIES ENVIRONMENT GAITDDS_SANITIZED=1)
  endif()
endforeach()
# Two fine-tunings besides the pipeline runs.
if(NOT GAITDDS_SANITIZE)
  set_tests_properties(integration.personalize PROPERTIES TIMEOUT 600)
endif()
# The soak of bench/soak/run.sh, 2 minutes with each fault once: the whole
# deployment, so nothing else runs beside it (PROCESSORS 2), as for the other
# deployment tests not in the sanitizer build; it reads the recordings with
# bench's gait-recorded-samples.
if(NOT GAITDDS_SANITIZE AND GAITDDS_BUILD_BENCHMARKS)
  add_test(NAME integration.soak
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/soak.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/soak)
  set_tests_properties(integration.soak PROPERTIES TIMEOUT 300 PROCESSORS 2 RESOURCE_LOCK realtime_pipeline
                       SKIP_RETURN_CODE 77)
endif()
# Foxglove's client and the page in headless Chromium on the live view, while
# two devices are replayed (the sanitizer build leaves it out, as the
# deployment tests: it measures the pipeline's deadline misses).
if(NOT GAITDDS_SANITIZE)
  add_test(NAME integration.live_view
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/live_view/run.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/live_view)
  set_tests_properties(integration.live_view PROPERTIES TIMEOUT 180 RESOURCE_LOCK realtime_pipeline
                       SKIP_RETURN_CODE 77)
endif()
# Foxglove's own readers on what replay_record recorded (needs its files).
set_tests_properties(integration.replay_record PROPERTIES FIXTURES_SETUP gaitdds_recording)
add_test(NAME integration.mcap_foxglove_decoders
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mcap_decode/run.sh ${CMAKE_CURRENT_BINARY_DIR}/replay_record)
set_tests_properties(integration.mcap_foxglove_decoders PROPERTIES FIXTURES_REQUIRED gaitdds_recording
                                                                   SKIP_RETURN_CODE 77 TIMEOUT 120)
