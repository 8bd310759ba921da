# estimator: gait phase and stair slope (docs/services.md).
dds:
  profiles_file: ../qos/gaitdds_profiles.xml
  domain_id: 0
log_level: info
status_period_ms: 1000

model: ../../models/sim/estimator.model
# devices: [right_shank]   # default: every device on gait/imu
idle_release_s: 60          # a device without a sample this long is released (0: never; docs/reliability.md)

calibration:
  # file: /var/lib/gaitdds/calibration.yaml   # or --calibration-file; online results are saved there
  online: true             # no calibration for a device → compute it from its first level walking
  online_walking_s: 20
  publish: true            # the estimator owns calibration: it publishes on gait/calibration
  follow_topic: true
  follow_from: estimator   # gait/calibration of other services' participants is refused and counted

gaps:
  max_bridged_samples: 4   # ≤ 20 ms missing: interpolate; longer: restart the window

standstill:                # NOT_WALKING once the rate stays below the threshold for
  gyro_threshold_radps: 0.6  # pause_factor x this walker's recent stance pauses,
  min_quiet_s: 0.2           # but at least min_quiet_s
  quiet_duration_s: 0.6      # and at most quiet_duration_s
  pause_factor: 1.5
  pause_memory_s: 4          # a pause is forgotten over this time
