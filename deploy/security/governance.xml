<?xml version="1.0" encoding="UTF-8"?>
<!--
  gaitdds DDS Security governance (docs/security.md). Signed by the permissions CA
  into governance.p7s by make-identities.sh; every participant must hold the same
  signed copy.

  Only authenticated participants with permissions signed by this deployment's
  permissions CA may join any gaitdds domain (0-230: Cyclone DDS refuses a
  governance naming a higher id); discovery, liveliness and every gait
  topic's data are encrypted and authenticated. The @..@ protection
  kinds come from make-identities.sh - -protection, chosen by measurement
  (docs/security.md, "What it costs").
-->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id_range><min>0</min><max>230</max></id_range>
      </domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>@RTPS_PROTECTION@</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>@METADATA_PROTECTION@</metadata_protection_kind>
          <data_protection_kind>@DATA_PROTECTION@</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
