# sensor_bridge: the MCU link and the devices on it (docs/services.md).
dds:
  profiles_file: ../qos/gaitdds_profiles.xml
  domain_id: 0
log_level: info
status_period_ms: 1000

link:
  serial:
    device: /dev/ttyACM0       # --serial-device overrides; gait-mcu-sim --pty makes one
    baud_rate: 921600
  # or, for an Ethernet MCU:
  # udp:
  #   listen: 0.0.0.0:5600
  #   mcu: 192.168.10.2:5601   # omit to answer whoever sent the last datagram
  # auth_key_file: /etc/gaitdds/mcu-link.key   # MAC on every frame, both ways (docs/mcu-protocol.md, version 2)

devices:
  - index: 0
    device_id: right_shank
    mounting: {anterior: +x, proximal: +y, right: +z}
    acc_range_g: 16
    gyro_range_dps: 2000

# Each device's last 4 s of gait/imu, for an estimator or classifier that
# restarts or lost its input: it rebuilds its filters from them instead of
# waiting 3 s of walking (docs/reliability.md). 0 = keep none; at most 20.
imu_history_s: 4

# A bridge that serves many devices: the samples the link held together go out
# as one gait/imu_batch and are answered in batches (docs/topics.md#batches).
batch_topics: false

downlink:
  deadline_ms: 10          # two sample periods without a new estimate → invalid
  max_age_ms: 30           # an estimate whose sample is older than this is never valid
  invalid_repeat_ms: 5     # while invalid, tell the MCU every sample period
  watchdog_period_ms: 1
