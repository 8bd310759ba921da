# classifier: locomotion mode (docs/services.md).
dds:
  profiles_file: ../qos/gaitdds_profiles.xml
  domain_id: 0
log_level: info
status_period_ms: 1000

model: ../../models/sim/classifier.model
idle_release_s: 60          # a device without a sample this long is released (0: never; docs/reliability.md)

calibration:
  online: false            # the estimator calibrates; the classifier uses what it publishes
  publish: false
  follow_topic: true
  follow_from: estimator   # gait/calibration of other services' participants is refused and counted

gaps:
  max_bridged_samples: 4

standstill:                # NOT_WALKING once the rate stays below the threshold for
  gyro_threshold_radps: 0.6  # pause_factor x this walker's recent stance pauses,
  min_quiet_s: 0.2           # but at least min_quiet_s
  quiet_duration_s: 0.6      # and at most quiet_duration_s
  pause_factor: 1.5
  pause_memory_s: 4          # a pause is forgotten over this time
