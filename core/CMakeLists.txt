# gaitdds_core: every algorithm of the method, with no DDS in it, so each one
# can be unit-tested without starting a participant.
add_library(gaitdds_core
  src/signal/feature_config.cpp
  src/signal/feature_extractor.cpp
  src/signal/feature_window.cpp
  src/signal/gait_phase.cpp
  src/signal/iir_filter.cpp
  src/signal/mounting.cpp
  src/signal/normalization.cpp
  src/signal/preprocessor.cpp
  src/signal/resample.cpp
  src/nn/adam.cpp
  src/nn/architecture.cpp
  src/nn/backprop.cpp
  src/nn/loss.cpp
  src/nn/mlp.cpp
  src/nn/small_gemv.cpp
  src/nn/trainer.cpp
  src/io/crc32.cpp
  src/io/recording.cpp
  src/io/yaml_config.cpp
  src/io/calibration_file.cpp
  src/io/atomic_file.cpp
  src/online/sequence_tracker.cpp
  src/online/standstill_detector.cpp
  src/online/device_pipeline.cpp
  src/model/model.cpp
  src/model/model_file.cpp
  src/model/predictor.cpp
  src/sim/gait_simulator.cpp
  src/sim/smooth_curves.cpp
  src/sim/scenarios.cpp
  src/labels/force_labels.cpp
  src/labels/foot_imu_events.cpp
  src/util/memory.cpp
  src/training/dataset.cpp
  src/training/train_config.cpp
  src/eval/evaluate.cpp
  src/eval/scores.cpp
  src/eval/stride_curves.cpp
  src/io/hugadb.cpp
  src/io/mcap.cpp
  src/io/ipol.cpp
  src/import/hugadb_import.cpp
  src/plot/svg_figure.cpp)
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
gaitdds_set_warnings(gaitdds_core)
if(GAITDDS_NATIVE_ARCH)
  target_compile_options(gaitdds_core INTERFACE $<INSTALL_INTERFACE:-march=native>)
endif()

install(DIRECTORY include/gaitdds DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
