# classifier: locomotion mode (docs/services.md).
dds:
  profiles_file: ../qos/gaitdds_profiles.xml
  domain_id: 0
log_level: info
status_period_ms: 1000

model: ../../models/sim/classifier.model

calibration:
  online: false            # the estimator calibrates; the classifier uses what it publishes
  publish: false
  follow_topic: true

gaps:
  max_bridged_samples: 4

standstill:
  gyro_threshold_radps: 0.6
  quiet_duration_s: 0.6
