# gaitdds_offline: what the tools need and the real-time path does not —
# training (training/), evaluation with the paper's protocol (eval/), the gait
# simulator (sim/), gait-event labelling (labels/), importers (import/), file
# formats (formats/: recordings, HuGaDB, IPOL, MCAP), figures (plot/) and the
# hyper-parameter search (tuning/).
# It builds on gaitdds_core; gaitdds_core never includes anything from here.
add_library(gaitdds_offline
  src/eval/cross_validation.cpp
  src/eval/estimate_check_rates.cpp
  src/eval/evaluate.cpp
  src/eval/mode_slope_fusion.cpp
  src/eval/recorded_answers.cpp
  src/eval/scores.cpp
  src/eval/standstill_timing.cpp
  src/eval/test_conditions.cpp
  src/eval/stride_curves.cpp
  src/formats/csv_fields.cpp
  src/formats/estimate_table.cpp
  src/formats/hugadb.cpp
  src/formats/ipol.cpp
  src/formats/mcap.cpp
  src/formats/recording.cpp
  src/import/hugadb_import.cpp
  src/import/resample.cpp
  src/import/sensor_changes.cpp
  src/labels/foot_imu_events.cpp
  src/labels/force_labels.cpp
  src/personalize/personalization.cpp
  src/plot/svg_figure.cpp
  src/sim/gait_simulator.cpp
  src/sim/scenarios.cpp
  src/sim/smooth_curves.cpp
  src/training/adam.cpp
  src/training/augmentation.cpp
  src/training/backprop.cpp
  src/training/dataset.cpp
  src/training/loss.cpp
  src/training/train_config.cpp
  src/training/train_model.cpp
  src/training/trainer.cpp
  src/training/training_log.cpp
  src/training/training_sets.cpp
  src/tuning/objective.cpp
  src/tuning/parzen_sampler.cpp
  src/tuning/search_space.cpp
  src/tuning/tuning_state.cpp)
add_library(gaitdds::offline ALIAS gaitdds_offline)
set_target_properties(gaitdds_offline PROPERTIES EXPORT_NAME offline POSITION_INDEPENDENT_CODE ON)
set_target_properties(gaitdds_offline PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
target_include_directories(gaitdds_offline PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(gaitdds_offline PUBLIC gaitdds::core)
gaitdds_set_warnings(gaitdds_offline)

install(DIRECTORY include/gaitdds DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
