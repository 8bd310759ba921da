# gaitdds_core: the real-time library. Everything a sample meets on its way
# from the IMU to an estimate: filters and features (signal/), the per-device
# online pipeline (online/), the networks' inference (nn/), model and
# calibration files (model/, io/) and the paper's constants. No DDS, and
# nothing from the offline library: tests/architecture/check_layers.sh fails
# the suite if a header here includes one from gaitdds/offline/.
add_library(gaitdds_core
  src/io/atomic_file.cpp
  src/io/calibration_file.cpp
  src/io/crc32.cpp
  src/io/yaml_config.cpp
  src/model/model.cpp
  src/model/model_file.cpp
  src/model/predictor.cpp
  src/nn/architecture.cpp
  src/nn/mlp.cpp
  src/nn/small_gemv.cpp
  src/nn/training_options.cpp
  src/online/device_pipeline.cpp
  src/online/estimate_checks.cpp
  src/online/output_smoother.cpp
  src/online/sample_rate_monitor.cpp
  src/online/sequence_tracker.cpp
  src/online/standstill_detector.cpp
  src/online/swing_direction_check.cpp
  src/signal/feature_config.cpp
  src/signal/feature_extractor.cpp
  src/signal/feature_window.cpp
  src/signal/gait_phase.cpp
  src/signal/iir_filter.cpp
  src/signal/mounting.cpp
  src/signal/normalization.cpp
  src/signal/preprocessor.cpp
  src/util/memory.cpp)
add_library(gaitdds::core ALIAS gaitdds_core)
set_target_properties(gaitdds_core PROPERTIES EXPORT_NAME core POSITION_INDEPENDENT_CODE ON)
# Eight sources per compiler run: most of them instantiate the same Eigen
# kernels, which a unity build compiles once per batch instead of once per file.
set_target_properties(gaitdds_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
target_include_directories(gaitdds_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(gaitdds_core PUBLIC cxx_std_20)
target_link_libraries(gaitdds_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX yaml-cpp)
# Eigen objects cross library boundaries, so every translation unit that uses
# them must agree on their alignment. Fixing it here, instead of passing
# -march=native on, lets a user's program built for any x86-64 CPU link the
# installed library (gaitdds::core carries no -march flag to its users).
target_compile_definitions(gaitdds_core PUBLIC EIGEN_MAX_ALIGN_BYTES=64)
gaitdds_set_warnings(gaitdds_core)

install(DIRECTORY include/gaitdds DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
