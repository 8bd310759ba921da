# recorder: every gaitdds topic → MCAP files (docs/recorder.md).
dds:
  profiles_file: ../qos/gaitdds_profiles.xml   # relative to this file
  domain_id: 0
log_level: info
status_period_ms: 1000
# gait/imu, gait/contact, gait/phase and gait/mode from their bundles (every
# sample, ~50 ms late, a tenth of a message per sample for their writers), or
# "samples": from the topics themselves, for writers without bundles.
streams_from: bundles
files:
  output_dir: ../../recordings   # relative to this file; created if missing
  file_prefix: gaitdds            # gaitdds-20261213T150102Z-000.mcap, -001, ...
  rotate_mb: 256                  # start a new file after this size ...
  rotate_after_s: 3600            # ... or after this long
  flush_period_ms: 50             # a SIGKILL loses at most ~this much (limit 100)
  retry_period_ms: 2000           # after a write error (disk full), try a new file this often
