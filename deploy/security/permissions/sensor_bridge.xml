<?xml version="1.0" encoding="UTF-8"?>
<!-- gaitdds DDS Security permissions of the sensor_bridge identity (docs/security.md).
     make-identities.sh fills in the subject and validity and signs it with the
     permissions CA into sensor_bridge/permissions.p7s. Everything not allowed is denied. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="gaitdds_sensor_bridge">
      <subject_name>@SUBJECT@</subject_name>
      <validity><not_before>@NOT_BEFORE@</not_before><not_after>@NOT_AFTER@</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
        <publish><topics>
          <topic>gait/imu</topic>
          <topic>gait/contact</topic>
          <topic>gait/mode_label</topic>
          <topic>gait/status</topic>
          <topic>gait/imu_history</topic>
          <topic>gait/imu_batch</topic>
          <topic>gait/imu_bundle</topic>
          <topic>gait/contact_bundle</topic>
        </topics></publish>
        <subscribe><topics>
          <topic>gait/phase</topic>
          <topic>gait/mode</topic>
          <topic>gait/imu_history_request</topic>
          <topic>gait/phase_batch</topic>
          <topic>gait/mode_batch</topic>
        </topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
